// The flight side of a coupled run (sweeps/coupled_flight.hpp, sweeps/coupled_run.hpp): the
// frames give the CFD the air velocity the 6-DoF flies in; a coupled run (NACA 0012 O-grid from
// tests/solver/coupling, F-16 mass, FLCS and pitch doublet) interrupted and restarted from its
// checkpoint continues on the same trajectory; predictor-corrector stays near the loose run.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/axes.hpp"
#include "core/error.hpp"
#include "flightsim/f16_models.hpp"
#include "flightsim/flcs/flcs_factory.hpp"
#include "flightsim/simulation/trimmed_start.hpp"
#include "solver/case/case_file.hpp"
#include "solver/steady/flow_setup.hpp"
#include "sweeps/coupled_flight.hpp"
#include "sweeps/coupled_run.hpp"
#include "sweeps/coupled_run_file.hpp"
#include "tests/solver/coupling/coupling_test_case.hpp"

namespace vft::sweeps {
namespace {

std::filesystem::path coupled_run_dir(const std::string& name) {
  return std::filesystem::path(VFT_BINARY_DIR) / "test-output" / "coupled-run" / name;
}

// Verification of the frames (docs/coupled.md): after a second of flight with a pitch doublet,
// the air velocity the moved mesh sees (free stream less the grid's translation velocity,
// turned into the body axes of the pose) is the 6-DoF's -v_body, to round-off (1e-12 of V).
// The CFD loads are held at zero here (no CFD): the 6-DoF flies on the fast model's control
// increments, gravity and thrust alone, which makes a motion with all six components.
TEST(CoupledFlight, MeshPoseGivesTheCfdThe6DofAirVelocity) {
  const auto fast = flightsim::make_f16_aircraft();
  auto flcs = flightsim::make_flcs("f16");
  trim::TrimTarget target;
  target.airspeed_m_s = 160.0;
  target.altitude_m = 3000.0;
  const auto trimmed = flightsim::trimmed_start(fast, *flcs, target);
  const CoupledAircraft coupled = coupled_aircraft(fast, true);
  const flightsim::AircraftModel& flown = coupled.model;
  const auto& aero = coupled.aero;
  const flightsim::PilotInputs trim_pilot = trimmed.pilot;
  CoupledFlightSpec spec;
  spec.mesh_axes = solver::MeshAxes::x_aft_z_up;
  spec.cg_mesh_m = Eigen::Vector3d(4.0, 0.0, 0.5);
  spec.moment_reference_mesh_m = spec.cg_mesh_m;
  spec.freestream_dynamic_pressure_Pa = 1.0e4;
  CoupledFlightController controller(
      flown, aero, *flcs,
      [trim_pilot] {
        return flightsim::make_maneuver("roll_360", {{"start_s", 0.1}}, trim_pilot);
      },
      trimmed.state, spec);
  const solver::RigidPose p0 = controller.initial_pose();
  EXPECT_NEAR((p0.rotation - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
  // The free stream of the case in mesh axes: -v_body(0) mapped from body to mesh axes.
  const Eigen::Matrix3d m = solver::body_from_mesh(spec.mesh_axes);
  const Eigen::Vector3d v0_body = trimmed.state.body.velocity_body_m_s;
  const Eigen::Vector3d freestream_mesh = m.transpose() * (-v0_body);
  solver::ControllerInput in;
  in.time_step_s = 0.02;
  in.pose = p0;
  for (int k = 0; k < 50; ++k) {
    in.step = k;
    in.time_s = 0.02 * k;
    const auto out = controller.advance(in);
    in.pose = out.pose;
  }
  const Eigen::Vector3d air_body =
      m * in.pose.rotation.transpose() * (freestream_mesh - in.pose.velocity);
  const Eigen::Vector3d v_body = controller.state().body.velocity_body_m_s;
  EXPECT_LT((air_body + v_body).norm(), 1e-12 * v_body.norm());
  // The body did move in every axis (a roll with the doublet's pitch coupling).
  EXPECT_GT(std::abs(controller.state().body.omega_body_rad_s.x()), 0.05);
  EXPECT_GT((in.pose.rotation - Eigen::Matrix3d::Identity()).norm(), 0.05);
  // Angular velocity of the pose = body rates mapped into the mesh axes of the moved body.
  const Eigen::Vector3d omega_body = m * in.pose.rotation.transpose() * in.pose.angular_velocity;
  EXPECT_LT((omega_body - controller.state().body.omega_body_rad_s).norm(), 1e-12);
}

CoupledRunSpec short_run() {
  CoupledRunSpec s;
  s.mach = 0.5;
  s.altitude_m = 3000.0;
  s.maneuver = "pitch_doublet";
  s.maneuver_parameters = {{"start_s", 0.0}, {"pulse_s", 0.03}, {"amplitude", 0.5}};
  s.duration_s = 0.06;
  s.time_step_s = 0.01;
  s.max_inner_iterations = 20;
  s.inner_drop_orders = 4.0;
  return s;
}

// Acceptance: "a coupled run interrupted and restarted from its checkpoint continues on the
// same trajectory". 6 coupling steps straight against 3, the process state dropped, and a
// restart from coupled_checkpoint.h5 for the other 3: the checkpoint holds the CFD levels
// U^n and U^(n-1), the pose, the 6-DoF, actuator, engine and FLCS states and the pilot's views,
// and every computation is deterministic, so the histories agree to the last bit (bound 1e-12
// of each column's scale, printed).
TEST(CoupledRun, RestartFromTheCheckpointContinuesTheSameTrajectory) {
  const auto straight_case =
      vft::testing::write_coupling_case(coupled_run_dir("restart"), "straight");
  const auto straight =
      run_coupled(short_run(), solver::read_case_file(straight_case), MPI_COMM_SELF, nullptr);
  ASSERT_EQ(straight.steps, 6);
  const auto split_case = vft::testing::write_coupling_case(coupled_run_dir("restart"), "split");
  auto first = short_run();
  first.stop_after_steps = 3;
  const auto a = run_coupled(first, solver::read_case_file(split_case), MPI_COMM_SELF, nullptr);
  ASSERT_EQ(a.steps, 3);
  auto second = short_run();
  second.restart = true;
  const auto b = run_coupled(second, solver::read_case_file(split_case), MPI_COMM_SELF, nullptr);
  ASSERT_EQ(b.steps, 6);
  ASSERT_EQ(b.steps_this_run, 3);
  ASSERT_EQ(b.history.rows(), straight.history.rows());
  double worst = 0;
  for (std::size_t c = 0; c < straight.history.columns().size(); ++c) {
    for (std::size_t r = 0; r < straight.history.rows(); ++r) {
      const double x = straight.history.at(r, c), y = b.history.at(r, c);
      worst = std::max(worst, std::abs(x - y) / std::max(std::abs(x), 1.0));
    }
  }
  EXPECT_LE(worst, 1e-12);
  std::printf("coupled restart: largest relative difference of %zu columns x %zu rows: %.3e\n",
              straight.history.columns().size(), straight.history.rows(), worst);
  // The doublet moved the aircraft: pitch rate away from trim.
  const auto q = straight.history.column("q_rad_s");
  EXPECT_GT(std::abs(q.back() - q.front()), 1e-3);
}

// The predictor-corrector option re-solves each step with the trapezoidal loads: it costs two
// CFD passes a step and stays near the loose run on this short, smooth doublet (alpha within
// 0.05 deg), while not being the same run.
TEST(CoupledRun, PredictorCorrectorStaysNearTheLooseRun) {
  const auto loose_case = vft::testing::write_coupling_case(coupled_run_dir("pc"), "loose");
  const auto loose =
      run_coupled(short_run(), solver::read_case_file(loose_case), MPI_COMM_SELF, nullptr);
  auto spec = short_run();
  spec.corrector_passes = 1;
  const auto pc_case = vft::testing::write_coupling_case(coupled_run_dir("pc"), "pc");
  const auto pc = run_coupled(spec, solver::read_case_file(pc_case), MPI_COMM_SELF, nullptr);
  const auto a = loose.history.column("alpha_rad"), b = pc.history.column("alpha_rad");
  ASSERT_EQ(a.size(), b.size());
  double largest = 0;
  for (std::size_t k = 0; k < a.size(); ++k) largest = std::max(largest, std::abs(a[k] - b[k]));
  EXPECT_LT(largest, 0.05 * std::numbers::pi / 180.0);
  EXPECT_GT(largest, 0.0);
  EXPECT_GT(pc.inner_iterations, loose.inner_iterations);
  std::printf(
      "predictor-corrector vs loose: largest |d alpha| %.3e deg, inner iterations %lld "
      "vs %lld\n",
      largest * 180.0 / std::numbers::pi, pc.inner_iterations, loose.inner_iterations);
}

std::filesystem::path write_run_file(const std::string& name, const std::string& text) {
  const auto dir = coupled_run_dir("files");
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(CoupledRunFile, ReadsItsKeysAndRejectsUnknownOnes) {
  write_run_file("libx.so", "");  // the library must exist; its contents matter only to dlopen
  const auto spec = read_coupled_run_file(
      write_run_file("good.toml",
                     "[flight]\nmach = 0.6\naltitude_m = 2000.0\nmaneuver = \"pitch_doublet\"\n"
                     "[flight.maneuver_parameters]\npulse_s = 0.4\n"
                     "[coupling]\nduration_s = 2.0\ntime_step_s = 0.005\ncorrector_passes = 1\n"
                     "control_increments = false\ncg_mesh_m = [1.0, 0.0, 0.5]\n"
                     "inner_freeze_limiter_after = 10\n"
                     "[cfd_trim]\nmax_iterations = 4\ncm_tolerance = 1e-4\n"
                     "[controller]\nlibrary = \"libx.so\"\noptions = \"a b\"\n"));
  EXPECT_DOUBLE_EQ(spec.mach, 0.6);
  EXPECT_DOUBLE_EQ(spec.altitude_m, 2000.0);
  EXPECT_DOUBLE_EQ(spec.maneuver_parameters.at("pulse_s"), 0.4);
  EXPECT_DOUBLE_EQ(spec.time_step_s, 0.005);
  EXPECT_EQ(spec.corrector_passes, 1);
  EXPECT_FALSE(spec.control_increments);
  EXPECT_EQ(spec.inner_freeze_limiter_after, 10);
  EXPECT_TRUE(spec.cfd_trim);  // a [cfd_trim] table turns it on
  EXPECT_EQ(spec.cfd_trim_max_iterations, 4);
  EXPECT_DOUBLE_EQ(spec.cfd_trim_cm_tolerance, 1e-4);
  ASSERT_TRUE(spec.cg_mesh_m.has_value());
  EXPECT_DOUBLE_EQ((*spec.cg_mesh_m)[2], 0.5);
  EXPECT_EQ(std::filesystem::path(spec.controller_library),
            std::filesystem::absolute(coupled_run_dir("files") / "libx.so")
                .lexically_normal());  // relative to the file, made absolute for dlopen
  try {
    (void)read_coupled_run_file(
        write_run_file("nolib.toml", "[controller]\nlibrary = \"libmissing.so\"\n"));
    FAIL() << "a missing controller library was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("nolib.toml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("library"), std::string::npos) << m;
    EXPECT_NE(m.find("libmissing.so"), std::string::npos) << m;
  }
  EXPECT_EQ(spec.controller_options, "a b");
  try {
    (void)read_coupled_run_file(
        write_run_file("bad.toml", "[flight]\nmach = 0.6\n[coupling]\ntime_stp_s = 0.01\n"));
    FAIL() << "an unknown key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("time_stp_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_coupled_run_file(write_run_file("empty.toml", "[coupling]\n")),
               InputError);
}

// Trim in CFD (Deliver 3) on the coupled run: the fast model's trim leaves the NACA 0012's
// CFD loads out of balance (its lift slope and moment are not the F-16's); the CFD trim
// corrects alpha, elevator and throttle until the loads the 6-DoF flies at t = 0 balance
// within the stated tolerances (0.2 % of the weight along body x and z, Cm 2e-4). Checked
// against the run itself: the CFD coefficients of the history's first row (what the 6-DoF
// flew) give the force balance the trim reported, and the fast-trimmed run's first row is
// out of balance by more.
TEST(CoupledRun, CfdTrimBalancesTheCfdLoadsAtTheStart) {
  auto spec = short_run();
  spec.duration_s = 0.02;
  spec.maneuver_parameters["start_s"] = 1.0;  // no stick input within the run
  spec.cfd_trim = true;
  const auto trimmed_case = vft::testing::write_coupling_case(coupled_run_dir("cfd-trim"), "cfd");
  const auto t = run_coupled(spec, solver::read_case_file(trimmed_case), MPI_COMM_SELF, nullptr);
  std::printf(
      "CFD trim: %d solutions, converged %d, alpha %.4f deg, elevator %.4f deg, throttle "
      "%.4f; unbalanced %.2e W (x), %.2e W (z), Cm %.2e\n",
      t.cfd_trim_solutions, t.cfd_trim_converged ? 1 : 0, t.trim_alpha_rad * 180 / std::numbers::pi,
      t.trim_elevator_rad * 180 / std::numbers::pi, t.trim_throttle, t.cfd_trim_unbalanced_x,
      t.cfd_trim_unbalanced_z, t.cfd_trim_unbalanced_cm);
  ASSERT_TRUE(t.cfd_trim_converged);
  EXPECT_GE(t.cfd_trim_solutions, 2);  // the fast trim was not already the CFD's
  EXPECT_LE(std::abs(t.cfd_trim_unbalanced_x), 2e-3);
  EXPECT_LE(std::abs(t.cfd_trim_unbalanced_z), 2e-3);
  EXPECT_LE(std::abs(t.cfd_trim_unbalanced_cm), 2e-4);
  // The fast trim's start, for comparison: its first-row nz and pitch acceleration show the
  // imbalance the CFD trim removed (after one 0.01-s step q has grown from the unbalanced Cm).
  auto fast_spec = spec;
  fast_spec.cfd_trim = false;
  const auto fast_case = vft::testing::write_coupling_case(coupled_run_dir("cfd-trim"), "fast");
  const auto f = run_coupled(fast_spec, solver::read_case_file(fast_case), MPI_COMM_SELF, nullptr);
  const auto nz_t = t.history.column("nz_g"), nz_f = f.history.column("nz_g");
  const auto q_t = t.history.column("q_rad_s"), q_f = f.history.column("q_rad_s");
  std::printf("first row nz: CFD trim %.5f, fast trim %.5f; q after 2 steps %.3e vs %.3e rad/s\n",
              nz_t.front(), nz_f.front(), q_t.back(), q_f.back());
  // nz = lift / weight in level flight (thrust along x): within the z tolerance of 1 (plus the
  // thrust's share at alpha, sin(alpha) T / W, under 1e-3 here).
  EXPECT_NEAR(nz_t.front(), 1.0, 3e-3);
  EXPECT_GT(std::abs(nz_f.front() - 1.0), std::abs(nz_t.front() - 1.0));
  EXPECT_LT(std::abs(q_t.back()), std::abs(q_f.back()));
}

// A CFD-trimmed run restarts on its own trim: the restart trims the fast model again with the
// offset recorded in cfd_trim.csv (17 digits) instead of repeating the CFD solutions, so the
// free stream, the FLCS's initialization and the pilot's trim inputs are those of the first
// part, and the histories agree to the last bit as without the CFD trim.
TEST(CoupledRun, CfdTrimmedRunRestartsOnTheSameTrim) {
  auto spec = short_run();
  spec.duration_s = 0.04;
  spec.cfd_trim = true;
  const auto straight_case =
      vft::testing::write_coupling_case(coupled_run_dir("cfd-trim-restart"), "straight");
  const auto straight =
      run_coupled(spec, solver::read_case_file(straight_case), MPI_COMM_SELF, nullptr);
  const auto split_case =
      vft::testing::write_coupling_case(coupled_run_dir("cfd-trim-restart"), "split");
  auto first = spec;
  first.stop_after_steps = 2;
  (void)run_coupled(first, solver::read_case_file(split_case), MPI_COMM_SELF, nullptr);
  auto second = spec;
  second.restart = true;
  const auto b = run_coupled(second, solver::read_case_file(split_case), MPI_COMM_SELF, nullptr);
  ASSERT_EQ(b.steps, 4);
  ASSERT_EQ(b.steps_this_run, 2);
  EXPECT_EQ(b.cfd_trim_solutions, 0);  // no CFD solution repeated
  EXPECT_DOUBLE_EQ(b.trim_alpha_rad, straight.trim_alpha_rad);
  ASSERT_EQ(b.history.rows(), straight.history.rows());
  double worst = 0;
  for (std::size_t c = 0; c < straight.history.columns().size(); ++c) {
    for (std::size_t r = 0; r < straight.history.rows(); ++r) {
      const double x = straight.history.at(r, c), y = b.history.at(r, c);
      worst = std::max(worst, std::abs(x - y) / std::max(std::abs(x), 1.0));
    }
  }
  EXPECT_LE(worst, 1e-12);
  std::printf("CFD-trimmed restart: largest relative difference %.3e\n", worst);
}

}  // namespace
}  // namespace vft::sweeps
