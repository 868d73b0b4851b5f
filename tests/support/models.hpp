#pragma once
// The arm models every model-generic test runs on, as a GoogleTest type list
// (TYPED_TEST_SUITE(Suite, test::AllModels, test::ModelName)): a test body
// written once, run for the Panda and the iiwa 14, named after Model::kName.

#include <gtest/gtest.h>

#include <string>

#include "coop/kinematics/iiwa14_model.hpp"
#include "coop/kinematics/panda_model.hpp"

namespace coop::test {

using AllModels = ::testing::Types<PandaModel, Iiwa14Model>;

/// Names typed tests Suite/panda.Test, Suite/iiwa14.Test.
struct ModelName {
  template <typename Model>
  static std::string GetName(int /*index*/) {
    return Model::kName;
  }
};

}  // namespace coop::test
