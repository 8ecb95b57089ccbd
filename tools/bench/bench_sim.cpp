// bench_sim: speed of the flight loop (physics + controller + IMU) on a scenario, default
// scenarios/default.yaml. Prints µs per physics step and the real-time factor.
//   build/release/tools/bench_sim [SCENARIO.yaml] [repeats]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rvio/sim/world/imu_sensor.h"
#include "rvio/sim/harness/scenario.h"

int main(int argc, char** argv) {
  using namespace rvio;
  const std::string path = argc > 1 ? argv[1] : RVIO_SOURCE_DIR "/scenarios/default.yaml";
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const sim::Scenario scenario = sim::loadScenario(path);
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    auto simulation = sim::makeSimulation(scenario);
    uint64_t samples = 0;
    simulation->add(std::make_unique<sim::ImuSensor>(scenario.sensors.imu, scenario.seed,
                                                     [&](const sim::ImuOutput&) { ++samples; }));
    const auto t1 = std::chrono::steady_clock::now();
    simulation->runUntil(sim::flightDurationNs(scenario, simulation->trajectory()));
    const auto t2 = std::chrono::steady_clock::now();
    const double build_s = std::chrono::duration<double>(t1 - t0).count();
    const double flight_s = std::chrono::duration<double>(t2 - t1).count();
    const double sim_s = nsToSeconds(simulation->now());
    std::printf("%s run %d: model %.1f ms, %.1f s flown in %.3f s: %.2f us/step, %.1fx real time, "
                "%llu IMU samples, tracking RMS %.4f m\n",
                scenario.name.c_str(), r, build_s * 1e3, sim_s, flight_s,
                flight_s / simulation->stats().steps * 1e6, sim_s / flight_s,
                static_cast<unsigned long long>(samples), simulation->stats().rmsPositionError());
  }
  return 0;
}
