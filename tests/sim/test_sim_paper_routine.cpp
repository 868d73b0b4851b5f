// The mixed teams on the paper's one-minute routine (lockstep, the stud):
// coordination keeps the internal load under a tenth of the uncoordinated
// run's, as on the short routine, for a Panda and an iiwa 14 and for two
// Pandas and an iiwa 14 (the README's figures). Release builds only: about
// 90 s of simulation, several minutes under the sanitizers.
#include "experiment_checks.hpp"

namespace coop::sim {
namespace {

TEST(SimPaperRoutine, PandaAndIiwaKeepTheStudsLoadUnderATenthWithoutContact) {
  test::expectCoordinationKeepsTheStudsLoadUnderATenth(
      COOP_SIM_PAPER_ROUTINE, {ArmModel::kPanda, ArmModel::kIiwa14}, "paper-mixed2");
}

TEST(SimPaperRoutine, TwoPandasAndAnIiwaKeepTheStudsLoadUnderATenthWithoutContact) {
  test::expectCoordinationKeepsTheStudsLoadUnderATenth(
      COOP_SIM_PAPER_ROUTINE, {ArmModel::kPanda, ArmModel::kPanda, ArmModel::kIiwa14},
      "paper-mixed3");
}

}  // namespace
}  // namespace coop::sim
