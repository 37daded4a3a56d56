#include "world/staircase.hpp"

#include <cassert>

namespace gremlins::world {

Staircase::Staircase(StairsParams p) : p_(p) {
  assert(p.count >= 1 && p.rise_m > 0 && p.tread_m > 0);
}

double Staircase::face_x(int j) const {
  assert(j >= 1 && j <= p_.count);
  return p_.first_face_m + (j - 1) * p_.tread_m;
}

double Staircase::level_z(int j) const {
  assert(j >= 0 && j <= p_.count);
  return j * p_.rise_m;
}

int Staircase::level_under(double x) const {
  int n = 0;
  while (n < p_.count && face_x(n + 1) < x) ++n;
  return n;
}

}  // namespace gremlins::world
