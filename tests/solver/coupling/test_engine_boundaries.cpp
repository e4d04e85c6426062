// Engine boundary values through the external-control interface: a controller asks for an inlet
// mass flow (the inlet face is a subsonic_outflow of the CFD domain: the flow leaves it into the
// engine) and the time loop drives the face's static pressure towards it, one
// update_outflow_pressure correction a physical step. Verified on a 2-D duct (4 x 1 m, 16 x 4
// quadrilaterals, total conditions at x = 0, the engine face at x = 4, slip walls): the
// requested mass flow, 10 % below the duct's own at the initial exit pressure, is met within the
// issue's 1 % once the ringing of the one-correction-a-step pressure update has settled. The
// fighter's inlet and nozzle are not run here (a mesh with an open nacelle and the engine model's
// mass flow are still missing; docs/coupled.md).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "solver/case/case_file.hpp"
#include "solver/coupling/coupled_time_loop.hpp"
#include "solver/mesh/box_mesh.hpp"
#include "solver/mesh/write_su2.hpp"
#include "solver/steady/run_case.hpp"

namespace vft::solver {
namespace {

class InletMassFlowController final : public ExternalController {
 public:
  explicit InletMassFlowController(double target) : target_(target) {}
  [[nodiscard]] std::string name() const override { return "inlet mass flow"; }
  [[nodiscard]] std::vector<std::string> requested_summaries() const override {
    return {"mass_flow:xmax", "mean_pressure:xmax"};
  }
  [[nodiscard]] RigidPose initial_pose() override { return {}; }
  ControllerOutput advance(const ControllerInput& at_n) override {
    measured_ = at_n.summaries.at("mass_flow:xmax");
    ControllerOutput out;
    out.engine.inlet_mass_flow_kg_s = target_;
    return out;
  }
  [[nodiscard]] double measured() const { return measured_; }

 private:
  double target_;
  double measured_ = 0;
};

std::filesystem::path write_duct_case(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  RectangleMeshOptions m;
  m.cells = {16, 4};
  m.lower = {0.0, 0.0};
  m.upper = {4.0, 1.0};
  m.kind = RectangleCells::quadrilaterals;
  write_su2(make_rectangle_mesh(m), dir / "duct.su2");
  const auto path = dir / "duct.toml";
  std::ofstream out(path);
  out << "[mesh]\nfile = \"" << (dir / "duct.su2").string() << "\"\naxes = \"x_aft_y_up\"\n"
      << "[flow]\nmach = 0.3\nalpha_deg = 0.0\npressure_pa = 101325.0\ntemperature_k = 288.15\n"
      << "[boundaries]\nymin = \"slip_wall\"\nymax = \"slip_wall\"\n"
      << "xmin = { kind = \"subsonic_inflow\", total_pressure_pa = 108000.0, "
         "total_temperature_k = 293.0, flow_direction = [1.0, 0.0, 0.0] }\n"
      << "xmax = { kind = \"subsonic_outflow\", static_pressure_pa = 101325.0 }\n"
      << "[numerics]\norder = 1\nlimiter = \"none\"\ncfl_start = 10.0\ncfl_max = 1e4\n"
      << "[convergence]\nmax_iterations = 300\nresidual_drop_orders = 8.0\n"
      << "[output]\ndirectory = \"" << (dir / "out").string() << "\"\n";
  return path;
}

TEST(CoupledEngineBoundaries, InletMassFlowMeetsItsTargetWithinOnePercent) {
  const auto dir = std::filesystem::path(VFT_BINARY_DIR) / "test-output" / "coupling" / "duct";
  auto prepared = prepare_case(read_case_file(write_duct_case(dir)), MPI_COMM_SELF, nullptr);
  PreparedCase& p = *prepared;
  SteadySolver solver(p.dual, p.gas, p.setups, p.solver_case.numerics, p.solver_case.convergence,
                      p.parallel);
  solver.initialize_uniform(p.freestream);
  (void)solver.run();
  std::size_t exit_marker = 0;
  while (p.markers[exit_marker] != "xmax") ++exit_marker;
  const double open = solver.discretization().mass_flow(exit_marker, solver.state());
  ASSERT_GT(open, 0.0);
  const double target = 0.9 * open;
  InletMassFlowController controller(target);
  CoupledLoopSpec spec;
  spec.time.time_step_s = 2e-3;
  spec.time.max_inner_iterations = 20;
  spec.time.inner_drop_orders = 4.0;
  spec.inlet_marker = "xmax";
  CoupledTimeLoop loop(p, solver, controller, spec);
  // One pressure correction a step against acoustic waves that cross the duct in about 6 steps:
  // the mass flow rings about the target and settles (+-1.5 % at 40 steps, +-0.6 % from 150).
  // Checked: every one of the last 50 of 200 steps within the 1 %.
  double worst_late = 0, last = 0;
  for (int k = 0; k < 200; ++k) {
    const auto rec = loop.step();
    last = rec.after.summaries.at("mass_flow:xmax");
    if (k >= 150) worst_late = std::max(worst_late, std::abs(last / target - 1.0));
  }
  std::printf(
      "duct: open %.4f kg/s/m, target %.4f, steps 151-200 within %.3f %%; face static "
      "pressure %.1f Pa (nodal mean %.1f Pa)\n",
      open, target, 100.0 * worst_late,
      solver.discretization().boundaries()[exit_marker].data.static_pressure,
      loop.current().summaries.at("mean_pressure:xmax"));
  EXPECT_LT(worst_late, 0.01);  // the 1 %
}

}  // namespace
}  // namespace vft::solver
