#include "mission/medium.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace gremlins::mission {
namespace {

behavior::TaskTable table_with_classes(int classes) {
  std::vector<behavior::ClassSpec> spec;
  for (int c = 0; c < classes; ++c)
    spec.push_back(
        {std::string(1, static_cast<char>('a' + c)), {static_cast<behavior::SetId>(c + 1)}});
  return behavior::TaskTable(classes, spec);
}

TEST(Medium, OverTheMacEveryClassHasItsBitOnTheSignBoard) {
  MediumConfig m;
  m.medium = MediumKind::mac;
  const des::RandomStreams streams(1, 0);
  const auto eight = table_with_classes(kMaxBoardClasses);
  EXPECT_NO_THROW(Medium(m, eight, 2, 1.0, 5.0, streams));
  const auto nine = table_with_classes(kMaxBoardClasses + 1);
  EXPECT_THROW(Medium(m, nine, 2, 1.0, 5.0, streams), std::invalid_argument);
  // The ideal medium carries boards as they are: any number of classes.
  m.medium = MediumKind::ideal;
  EXPECT_NO_THROW(Medium(m, nine, 2, 1.0, 5.0, streams));
}

}  // namespace
}  // namespace gremlins::mission
