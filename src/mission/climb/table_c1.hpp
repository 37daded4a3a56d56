#pragma once
// Table C.1 of the thesis (appendix C, "Results of Stair Climbing Trials"): the 34
// climbing trials of the three-robot chain on the three-stair staircase of section 7.2,
// as printed (times are given to the quarter minute). Reference data only: the
// climb-trials experiment writes it to the output's "reference" block, and
// table_c1_validation.hpp compares the model's predictions with it.

#include <array>
#include <string_view>

namespace gremlins::mission {

struct TableC1Trial {
  int trial;
  std::string_view outcome;  // "success", "power", "mechanical", "sensor"
  int stair_reached;
  int time_s;
  std::string_view notes;
};

inline constexpr std::array<TableC1Trial, 34> kTableC1{{
    {1, "power", 1, 90, "Robot 2 battery drained"},
    {2, "mechanical", 1, 30, "Robot 1 bumper switch caught on stair"},
    {3, "success", 3, 255, "Successful ascension"},
    {4, "success", 3, 300, "Successful ascension"},
    {5, "power", 2, 120, "Robot 1 battery drained"},
    {6, "sensor", 3, 210, "Robot 3 retracted opto did not trigger"},
    {7, "mechanical", 2, 120, "Robot 3 shaft coupling failed"},
    {8, "success", 3, 225, "Successful ascension"},
    {9, "power", 2, 90, "Robot 3 battery drained"},
    {10, "sensor", 1, 60, "Couple disengaged"},
    {11, "success", 3, 225, "Successful ascension"},
    {12, "mechanical", 2, 135, "Robot 2 lifting mechanism jammed"},
    {13, "power", 3, 195, "Robots 2 & 3 battery drained"},
    {14, "power", 2, 105, "Robot 1 insufficient power for lifting"},
    {15, "mechanical", 1, 45, "Robot 3 bumper jammed on stair"},
    {16, "power", 1, 90, "Robot 2 battery drained"},
    {17, "success", 3, 270, "Successful ascension"},
    {18, "power", 2, 150, "Robot 3 battery drained"},
    {19, "power", 2, 180, "Robot 3 battery drained"},
    {20, "mechanical", 3, 240, "Robot 2 shaft couple failed"},
    {21, "success", 3, 360, "Successful ascension"},
    {22, "power", 2, 240, "All robot batteries drained"},
    {23, "sensor", 2, 150, "Robot 1 stair sensor disengaged"},
    {24, "mechanical", 1, 30, "Robot 1 lifting mechanism failed"},
    {25, "mechanical", 2, 135, "Robot 1 bumper switch caught on stair"},
    {26, "success", 3, 285, "Successful ascension"},
    {27, "sensor", 2, 150, "Robot 2 extended optp did not trigger"},
    {28, "success", 3, 255, "Successful ascension"},
    {29, "power", 2, 180, "Robot 3 battery drained"},
    {30, "mechanical", 3, 240, "Robot 2 bumper torn off"},
    {31, "power", 2, 165, "Robot 2 battery drained"},
    {32, "power", 2, 180, "Robot 3 battery drained"},
    {33, "power", 1, 90, "Robot 3 battery drained"},
    {34, "mechanical", 2, 180, "Robot 1 lifting motor seized"},
}};

// The resolution of the printed times [s].
inline constexpr int kTableC1TimeStep_s = 15;

}  // namespace gremlins::mission
