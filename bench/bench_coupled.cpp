// Coupled runs (issue 12): the cost of one physical time step of the coupled time loop
// (solver/coupling/coupled_time_loop.hpp) against one steady implicit iteration of the same case,
// on the NACA 0012 O-grid of the coupling tests (288 nodes, 2-D), one rank. The step runs a fixed
// number of inner iterations (the drop target is out of reach), so the ratio reads as "inner
// iterations x (one iteration + the time term) + the loop's own work" (loads, pose, controller).
// Figures: bench/RESULTS.md "Coupled runs".
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "solver/case/case_file.hpp"
#include "solver/coupling/coupled_time_loop.hpp"
#include "solver/parallel/mpi_session.hpp"
#include "solver/steady/run_case.hpp"
#include "tests/solver/coupling/coupling_test_case.hpp"

namespace {

using namespace vft::solver;

// A rotation of a few degrees about z, as a controller would return step by step.
class BenchPitchController final : public ExternalController {
 public:
  [[nodiscard]] std::string name() const override { return "bench pitch"; }
  [[nodiscard]] RigidPose initial_pose() override { return pose_at(0.0); }
  ControllerOutput advance(const ControllerInput& at_n) override {
    ControllerOutput out;
    out.pose = pose_at(at_n.time_s + at_n.time_step_s);
    return out;
  }

 private:
  static RigidPose pose_at(double t) {
    const double a = 0.03 * std::sin(60.0 * t);
    RigidPose p;
    p.rotation << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    p.pivot = Eigen::Vector3d(0.25, 0, 0);
    p.angular_velocity = Eigen::Vector3d(0, 0, 0.03 * 60.0 * std::cos(60.0 * t));
    return p;
  }
};

struct BenchCase {
  std::unique_ptr<PreparedCase> prepared;
  std::unique_ptr<SteadySolver> solver;
  BenchCase() {
    const auto dir = std::filesystem::temp_directory_path() / "vft-bench-coupled";
    const auto file = vft::testing::write_coupling_case(dir, "bench");
    prepared = prepare_case(read_case_file(file), MPI_COMM_SELF, nullptr);
    PreparedCase& p = *prepared;
    solver = std::make_unique<SteadySolver>(p.dual, p.gas, p.setups, p.solver_case.numerics,
                                            p.solver_case.convergence, p.parallel);
    solver->initialize_uniform(p.freestream);
    (void)solver->run();
  }
};

void BM_SteadyIteration(benchmark::State& state) {
  BenchCase c;
  for (auto _ : state) benchmark::DoNotOptimize(c.solver->iterate());
}
BENCHMARK(BM_SteadyIteration)->Unit(benchmark::kMillisecond);

// arg: inner iterations per physical step
void BM_CoupledStep(benchmark::State& state) {
  BenchCase c;
  BenchPitchController controller;
  CoupledLoopSpec spec;
  spec.time.time_step_s = 2e-3;
  spec.time.max_inner_iterations = static_cast<int>(state.range(0));
  spec.time.inner_drop_orders = 15.0;  // out of reach: always the fixed count
  CoupledTimeLoop loop(*c.prepared, *c.solver, controller, spec);
  for (auto _ : state) benchmark::DoNotOptimize(loop.step());
  state.counters["inner"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_CoupledStep)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi;  // the solver calls MPI even on one rank
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
