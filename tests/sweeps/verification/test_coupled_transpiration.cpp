// Control deflections in the flow of a coupled run by transpiration (docs/coupled.md "Control
// surfaces"), on a small NACA 0012 O-grid with a 25 % flap as its own marker: the flap stands in
// for the elevator (a surface named "htail", so flightsim's elevator maps onto it, sweeps/
// coupled_surfaces.hpp). (a) A body held fixed with a deflection held reproduces the steady
// transpired solution; (b) a coupled run in transpiration mode restarted from its checkpoint
// continues on the same trajectory; (c) the FLCS's elevator reaches the flow: the CFD's own Cm
// follows it with the flap's sign and steady effectiveness.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "solver/case/case_file.hpp"
#include "solver/coupling/coupled_time_loop.hpp"
#include "sweeps/cfd_trim_point.hpp"
#include "sweeps/coupled_run.hpp"
#include "sweeps/coupled_run_file.hpp"
#include "tests/solver/naca_ogrid.hpp"

namespace vft::sweeps {
namespace {

constexpr double kFlapDeg = std::numbers::pi / 180.0;
constexpr double kElevatorHingeX = 0.75;

std::filesystem::path flap_dir(const std::string& name) {
  return std::filesystem::path(VFT_BINARY_DIR) / "test-output" / "coupled-transpiration" / name;
}

// The coupling tests' 32 x 8 O-grid (a coupled step costs milliseconds) with the flap marker, at
// M 0.5 and alpha 1 deg, the moment reference at the quarter chord.
solver::SolverCase transpired_flap_case(const std::string& name) {
  const auto dir = flap_dir(name);
  std::filesystem::create_directories(dir);
  vft::testing::NacaOgrid g;
  g.flap_hinge_x = kElevatorHingeX;
  vft::testing::write_naca_ogrid(dir / "flap.su2", g);
  std::ofstream(dir / "case.toml")
      << "[mesh]\nfile = \"" << (dir / "flap.su2").string() << "\"\naxes = \"x_aft_y_up\"\n"
      << "[flow]\nmach = 0.5\nalpha_deg = 1.0\n"
      << "[reference]\nmoment_reference_m = [0.25, 0.0, 0.0]\n"
      << "[boundaries]\nairfoil = \"slip_wall\"\nflap = \"slip_wall\"\nfarfield = \"farfield\"\n"
      << "[numerics]\nlimiter = \"none\"\ncfl_start = 10.0\ncfl_max = 1e4\n"
      << "first_order_iterations = 10\nlinear_tolerance = 0.01\nlinear_max_iterations = 60\n"
      << "[convergence]\nmax_iterations = 600\nresidual_drop_orders = 10.0\n"
      << "[output]\ndirectory = \"" << (dir / "out").string() << "\"\n";
  return solver::read_case_file(dir / "case.toml");
}

// Trailing edge down is right-handed about -z in these mesh axes (x aft, y up), the elevator's +.
std::vector<solver::ControlSurface> elevator_flap() {
  return {
      solver::ControlSurface{"htail", {"flap"}, {{kElevatorHingeX, 0.0, 0.0}, {0.0, 0.0, -1.0}}}};
}

// Holds the body and a deflection of the surface "htail" (rate 0).
class HeldDeflection final : public solver::FixedPoseController {
 public:
  double deflection_rad = 0;
  solver::ControllerOutput advance(const solver::ControllerInput& in) override {
    auto out = FixedPoseController::advance(in);
    out.deflections_rad["htail"] = deflection_rad;
    out.deflection_rates_rad_s["htail"] = 0.0;
    return out;
  }
};

// (a) The loop adds nothing to a deflection: the steady transpired solution at 2 deg is the
// coupled loop's start, and 10 steps with the body and the deflection held keep its loads to
// 1e-6 of the lift force (the bound for the fixed body; what is left is the inner
// iterations' residual, the steady solution being converged 10 orders). The deflection is then
// set to 0 in the loop: the loads move to the undeflected steady solution's (within 5 % of the
// deflection's effect after 20 steps, 34 chords of travel), so the loop's deflection is what
// the flow sees, not a leftover of the steady solve.
TEST(CoupledTranspiration, HeldDeflectionReproducesTheSteadyTranspiredSolution) {
  CfdTrimPoint point(transpired_flap_case("held"), MPI_COMM_SELF, elevator_flap(), nullptr);
  const auto deflected = point.solve(1.0, 0.0, {{"htail", 2.0 * kFlapDeg}});
  ASSERT_GE(deflected.steady.residual_drop_orders, 9.0);
  HeldDeflection controller;
  controller.deflection_rad = 2.0 * kFlapDeg;
  solver::CoupledLoopSpec ls;
  ls.time.time_step_s = 0.01;
  ls.time.max_inner_iterations = 30;
  ls.time.inner_drop_orders = 4.0;
  ls.surfaces = point.surfaces();
  solver::CoupledTimeLoop loop(point.prepared(), point.solver(), controller, ls);
  const double lift_scale = deflected.total.force.norm();
  const double moment_scale = deflected.total.moment.norm();
  double worst_force = 0, worst_moment = 0;
  for (int k = 0; k < 10; ++k) {
    const auto rec = loop.step();
    worst_force = std::max(worst_force, (rec.after.total.force - deflected.total.force).norm());
    worst_moment = std::max(worst_moment, (rec.after.total.moment - deflected.total.moment).norm());
  }
  std::printf("held 2-deg flap, 10 coupled steps: force %.3e, moment %.3e (relative)\n",
              worst_force / lift_scale, worst_moment / moment_scale);
  EXPECT_LE(worst_force, 1e-6 * lift_scale);
  EXPECT_LE(worst_moment, 1e-6 * moment_scale);

  controller.deflection_rad = 0.0;
  for (int k = 0; k < 20; ++k) (void)loop.step();
  const auto loop_force = loop.current().total.force;
  CfdTrimPoint clean_point(transpired_flap_case("held-clean"), MPI_COMM_SELF, elevator_flap(),
                           nullptr);
  const auto clean = clean_point.solve(1.0, 0.0, {{"htail", 0.0}});
  const double effect = (deflected.total.force - clean.total.force).norm();
  std::printf("flap back to 0 in the loop: %.2e of the deflection's force effect left\n",
              (loop_force - clean.total.force).norm() / effect);
  EXPECT_GT(effect, 0.05 * lift_scale);  // the 2 deg made a difference to undo
  EXPECT_LT((loop_force - clean.total.force).norm(), 0.05 * effect);
}

CoupledRunSpec flap_run() {
  CoupledRunSpec s;
  s.mach = 0.5;
  s.altitude_m = 3000.0;
  s.maneuver = "pitch_doublet";
  s.maneuver_parameters = {{"start_s", 0.0}, {"pulse_s", 0.1}, {"amplitude", 0.5}};
  s.duration_s = 0.06;
  s.time_step_s = 0.01;
  s.max_inner_iterations = 20;
  s.inner_drop_orders = 4.0;
  s.surfaces = elevator_flap();
  return s;
}

double largest_difference(const flightsim::TimeHistory& a, const flightsim::TimeHistory& b) {
  double worst = 0;
  for (std::size_t c = 0; c < a.columns().size(); ++c) {
    for (std::size_t r = 0; r < a.rows(); ++r) {
      const double x = a.at(r, c), y = b.at(r, c);
      worst = std::max(worst, std::abs(x - y) / std::max(std::abs(x), 1.0));
    }
  }
  return worst;
}

// (b) The deflection state needs no checkpoint of its own: each step the loop sets every
// transpired surface's deflection and rate from the controller's output, which comes from its
// restored state (actuators, FLCS), and the loads at t^n do not depend on the transpiration
// field. 6 steps straight against 3 + a restart for 3: every history column to the last bit
// (bound 1e-12 of each column's scale, as for the increments run).
TEST(CoupledTranspiration, RestartContinuesTheSameTrajectory) {
  const auto straight =
      run_coupled(flap_run(), transpired_flap_case("straight"), MPI_COMM_SELF, nullptr);
  ASSERT_EQ(straight.steps, 6);
  EXPECT_EQ(straight.control_mode, "transpiration");
  ASSERT_EQ(straight.transpired_surfaces, std::vector<std::string>{"htail"});
  EXPECT_NE(straight.control_note.find("htail (elevator)"), std::string::npos)
      << straight.control_note;
  for (const double v : straight.history.column("control_transpiration")) EXPECT_EQ(v, 1.0);
  auto first = flap_run();
  first.stop_after_steps = 3;
  const auto split_case = transpired_flap_case("split");
  const auto a = run_coupled(first, split_case, MPI_COMM_SELF, nullptr);
  ASSERT_EQ(a.steps, 3);
  auto second = flap_run();
  second.restart = true;
  const auto b = run_coupled(second, split_case, MPI_COMM_SELF, nullptr);
  ASSERT_EQ(b.steps, 6);
  ASSERT_EQ(b.history.rows(), straight.history.rows());
  const double worst = largest_difference(straight.history, b.history);
  std::printf("transpiration restart: largest relative difference %.3e\n", worst);
  EXPECT_LE(worst, 1e-12);
  // The elevator moved within the run (so the restart carried a moving deflection).
  const auto e = straight.history.column("elevator_rad");
  EXPECT_GT(std::abs(e.back() - e.front()), 0.5 * kFlapDeg);
}

// (c) The FLCS's elevator reaches the flow. The same doublet flown with the flap transpiring
// and with the fast model's increments (the flow never sees the flap): the difference of the
// CFD's own Cm, dCm(t) = Cm_T(t) - Cm_I(t), is the flap's. At t = 0 both are steady solutions,
// so dCm(0) = Cm_delta delta_trim gives the steady effectiveness Cm_delta (negative: trailing
// edge down is nose down); as the FLCS moves the elevator, dCm changes by Cm_delta times the
// elevator's change, within the unsteady lag of a ramped flap over 10 chords of travel and the
// two flights' small divergence (bound 0.6-1.4, measured printed).
TEST(CoupledTranspiration, FlcsElevatorReachesTheFlow) {
  const auto t =
      run_coupled(flap_run(), transpired_flap_case("elevator-t"), MPI_COMM_SELF, nullptr);
  auto increments = flap_run();
  increments.control_mode = "increments";
  const auto i =
      run_coupled(increments, transpired_flap_case("elevator-i"), MPI_COMM_SELF, nullptr);
  EXPECT_EQ(i.control_mode, "increments");
  for (const double v : i.history.column("control_transpiration")) EXPECT_EQ(v, 0.0);
  const auto cm_t = t.history.column("CFD_Cm"), cm_i = i.history.column("CFD_Cm");
  const auto e = t.history.column("elevator_rad");
  ASSERT_EQ(cm_t.size(), cm_i.size());
  const std::size_t last = cm_t.size() - 1;
  const double d0 = cm_t[0] - cm_i[0], dn = cm_t[last] - cm_i[last];
  const double cm_delta = d0 / e[0];
  const double ratio = (dn - d0) / (cm_delta * (e[last] - e[0]));
  std::printf(
      "elevator %.4f -> %.4f deg; CFD dCm %.3e -> %.3e; steady Cm_delta %.4f per rad; "
      "change over the steady prediction %.3f\n",
      e[0] / kFlapDeg, e[last] / kFlapDeg, d0, dn, cm_delta, ratio);
  ASSERT_GT(std::abs(e[0]), 0.2 * kFlapDeg);  // a trim deflection to measure Cm_delta by
  ASSERT_GT(std::abs(e[last] - e[0]), 0.5 * kFlapDeg);
  EXPECT_LT(cm_delta, 0.0);
  EXPECT_GT(ratio, 0.6);
  EXPECT_LT(ratio, 1.4);
}

// The CFD trim with the elevator in the flow: the flap's own CFD effectiveness trims the
// moment (the Jacobian stays the fast model's), to the run's tolerances.
TEST(CoupledTranspiration, CfdTrimWithTheElevatorInTheFlowBalances) {
  auto spec = flap_run();
  spec.duration_s = 0.01;
  spec.maneuver_parameters["start_s"] = 1.0;
  spec.cfd_trim = true;
  spec.cfd_trim_max_iterations = 10;  // 8 needed (printed); the run default 6 stops short
  const auto r = run_coupled(spec, transpired_flap_case("cfd-trim"), MPI_COMM_SELF, nullptr);
  std::printf(
      "CFD trim, elevator in the flow: %d solutions, converged %d, alpha %.4f deg, elevator "
      "%.4f deg; unbalanced %.2e W (x), %.2e W (z), Cm %.2e\n",
      r.cfd_trim_solutions, r.cfd_trim_converged ? 1 : 0, r.trim_alpha_rad / kFlapDeg,
      r.trim_elevator_rad / kFlapDeg, r.cfd_trim_unbalanced_x, r.cfd_trim_unbalanced_z,
      r.cfd_trim_unbalanced_cm);
  ASSERT_TRUE(r.cfd_trim_converged);
  EXPECT_LE(std::abs(r.cfd_trim_unbalanced_z), 2e-3);
  EXPECT_LE(std::abs(r.cfd_trim_unbalanced_cm), 2e-4);
}

// A CFD-trimmed run with the elevator in the flow restarts on the same trim: the restart trims the
// fast model again with the recorded offset and prepares the flow with that trim's deflections
// (no CFD solution repeated); 2 steps straight against 1 + a restart for 1, to the last bit.
TEST(CoupledTranspiration, CfdTrimmedRestartContinuesTheSameTrajectory) {
  auto spec = flap_run();
  spec.duration_s = 0.02;
  spec.cfd_trim = true;
  spec.cfd_trim_max_iterations = 10;
  const auto straight =
      run_coupled(spec, transpired_flap_case("trim-straight"), MPI_COMM_SELF, nullptr);
  ASSERT_TRUE(straight.cfd_trim_converged);
  auto first = spec;
  first.stop_after_steps = 1;
  const auto split = transpired_flap_case("trim-split");
  (void)run_coupled(first, split, MPI_COMM_SELF, nullptr);
  auto second = spec;
  second.restart = true;
  const auto b = run_coupled(second, split, MPI_COMM_SELF, nullptr);
  EXPECT_EQ(b.cfd_trim_solutions, 0);
  ASSERT_EQ(b.history.rows(), straight.history.rows());
  const double worst = largest_difference(straight.history, b.history);
  std::printf("CFD-trimmed transpiration restart: largest relative difference %.3e\n", worst);
  EXPECT_LE(worst, 1e-12);
}

// The run file's aircraft through run_coupled: the example fighter's surfaces on this mesh (which
// has none of their markers) fall back to the increments, said in the note and the history; asked
// for explicitly, transpiration stops before any CFD with the run file, the key and the first
// missing marker named.
TEST(CoupledTranspiration, FighterFileOnAStandInMeshFallsBackToIncrements) {
  const auto dir = flap_dir("files");
  std::filesystem::create_directories(dir);
  const auto aircraft =
      std::filesystem::path(VFT_SOURCE_DIR) / "examples" / "aircraft" / "generic_fighter.toml";
  const std::string flight =
      "[flight]\nmach = 0.5\naltitude_m = 3000.0\nmaneuver = \"pitch_doublet\"\naircraft = \"" +
      aircraft.string() + "\"\n[coupling]\nduration_s = 0.02\ntime_step_s = 0.01\n";
  std::ofstream(dir / "auto.toml") << flight;
  const auto spec = read_coupled_run_file(dir / "auto.toml");
  const auto r = run_coupled(spec, transpired_flap_case("fighter-auto"), MPI_COMM_SELF, nullptr);
  EXPECT_EQ(r.control_mode, "increments");
  EXPECT_TRUE(r.transpired_surfaces.empty());
  EXPECT_NE(r.control_note.find("none of " + aircraft.string()), std::string::npos)
      << r.control_note;
  for (const double v : r.history.column("control_transpiration")) EXPECT_EQ(v, 0.0);
  for (const double v : r.history.column("control_increments")) EXPECT_EQ(v, 1.0);
  std::ofstream(dir / "explicit.toml") << flight << "control_surfaces = \"transpiration\"\n";
  try {
    (void)run_coupled(read_coupled_run_file(dir / "explicit.toml"),
                      transpired_flap_case("fighter-explicit"), MPI_COMM_SELF, nullptr);
    FAIL() << "transpiration on a mesh without the surfaces' markers was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("explicit.toml"), std::string::npos) << m;
    EXPECT_NE(m.find("coupling.control_surfaces"), std::string::npos) << m;
    EXPECT_NE(m.find("is not a slip_wall marker"), std::string::npos) << m;
    EXPECT_NE(m.find("flap.su2"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace vft::sweeps
