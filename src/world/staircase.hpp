#pragma once
// Side view of the staircase of thesis section 7.1.2: `count` identical stairs of height
// `rise_m` and depth `tread_m`; the first riser (face) stands `first_face_m` ahead of the
// chain's starting position (x = 0 is the front of the leading robot at the start).
//
// Coordinates: x forward along the floor, z up, metres. Level 0 is the floor; level j
// (1..count) is the tread on top of riser j, at height z = j * rise_m, spanning
// [face_x(j), face_x(j+1)) (the top tread, level `count`, extends to infinity).

namespace gremlins::world {

struct StairsParams {
  int count = 3;               // stairs in the flight (thesis: 3)
  double rise_m = 0.20;        // riser height (thesis: 20 cm)
  double tread_m = 0.20;       // tread depth (thesis: 20 cm)
  double first_face_m = 0.10;  // distance from the chain's front to the first riser (10 cm)
};

class Staircase {
 public:
  explicit Staircase(StairsParams p = {});
  int count() const { return p_.count; }
  const StairsParams& params() const { return p_; }
  // x of riser j, 1 <= j <= count.
  double face_x(int j) const;
  // Height of level j (0 = floor), 0 <= j <= count.
  double level_z(int j) const;
  // Level of the surface under x: the number of risers with face_x < x (strict, so a
  // point exactly on a face is still in front of it).
  int level_under(double x) const;

 private:
  StairsParams p_;
};

}  // namespace gremlins::world
