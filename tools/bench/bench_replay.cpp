// bench_replay: `radvio replay` against `radvio run` on one scenario and set of configurations.
// Flies the scenario live into the configurations (as radvio run), records it (unless the dataset
// folder exists), then replays the dataset and prints, median over the repeats: wall and CPU time
// of the live run and of the replay, their ratios, where the replay's time goes (reading and
// checking the CSVs and PNG headers, decoding the images, each configuration's estimator), and the
// dataset's size per minute of flight. The machine is shared, so wall times depend on its load
// (printed); CPU times do not.
//   build/release/tools/bench_replay [SCENARIO.yaml] [--configs LIST] [--dataset DIR]
//                                    [--jobs N] [--repeats N] [--live-repeats N]
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rvio/sim/stream/dataset.h"
#include "rvio/sim/harness/live_run.h"
#include "rvio/sim/pipeline/run_pipeline.h"

namespace {

using namespace rvio;
namespace fs = std::filesystem;

struct Cost {
  double wall_s = 0, cpu_s = 0;
};

double processCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

template <typename F>
Cost measure(F&& f) {
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = processCpuS();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(),
          processCpuS() - c0};
}

Cost median(std::vector<Cost> v) {
  const auto mid = [](std::vector<double> x) {
    std::sort(x.begin(), x.end());
    return x.size() % 2 ? x[x.size() / 2] : 0.5 * (x[x.size() / 2 - 1] + x[x.size() / 2]);
  };
  std::vector<double> w, c;
  for (const Cost& x : v) {
    w.push_back(x.wall_s);
    c.push_back(x.cpu_s);
  }
  return {mid(w), mid(c)};
}

std::string load() {
  std::ifstream f("/proc/loadavg");
  double one = 0;
  f >> one;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", one);
  return buf;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  for (size_t start = 0; start <= list.size();) {
    const size_t comma = std::min(list.find(',', start), list.size());
    out.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

struct NullSink : sim::MessageSink {
  void onImu(const ImuSample&) override {}
  void onImage(const Image&) override {}
  void onRadar(const RadarScan&) override {}
};

double estimatorCpuS(const sim::SinkStats& s) {
  return (s.imu_cpu_ns + s.image_cpu_ns + s.radar_cpu_ns) * 1e-9;
}

uint64_t folderBytes(const std::string& dir) {
  uint64_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) n += e.file_size();
  }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines as they come
  std::string scenario_path = RVIO_SOURCE_DIR "/scenarios/forest1.yaml";
  std::string configs_arg = "rio,vio,radvio,rrxio", dataset_dir;
  int repeats = 3, live_repeats = 1, jobs = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--configs" && has_value) configs_arg = argv[++i];
    else if (a == "--dataset" && has_value) dataset_dir = argv[++i];
    else if (a == "--jobs" && has_value) jobs = std::atoi(argv[++i]);
    else if (a == "--repeats" && has_value) repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--live-repeats" && has_value) live_repeats = std::max(0, std::atoi(argv[++i]));
    else if (!a.empty() && a[0] != '-') scenario_path = a;
    else {
      std::fprintf(stderr, "usage: bench_replay [SCENARIO.yaml] [--configs LIST] [--dataset DIR] "
                           "[--jobs N] [--repeats N] [--live-repeats N]\n");
      return 2;
    }
  }
  const std::vector<std::string> configs = split(configs_arg);
  if (jobs < 0) jobs = static_cast<int>(configs.size());
  const sim::Scenario scenario = sim::loadScenario(scenario_path);
  if (dataset_dir.empty()) dataset_dir = "/tmp/bench_replay_" + scenario.name;
  std::printf("bench_replay: %s, configurations %s, replay with %d estimator threads, load %s\n",
              scenario.name.c_str(), configs_arg.c_str(), jobs, load().c_str());

  // the live run, as radvio run: flight, sensors and rendering, configurations on the main thread
  std::vector<Cost> live;
  double flown_s = 0;
  for (int r = 0; r < live_repeats; ++r) {
    sim::RunPipeline pipeline(configs, sim::scenarioCalibration(scenario), scenario.estimator);
    const Cost c = measure([&] { flown_s = sim::flyScenario(scenario, pipeline).duration_s; });
    double estimators_s = 0;
    for (const sim::SinkStats& s : pipeline.fanOut().stats()) estimators_s += estimatorCpuS(s);
    std::printf("  live run %d: %.1f s wall, %.1f s CPU (configurations %.1f s CPU), load %s\n", r,
                c.wall_s, c.cpu_s, estimators_s, load().c_str());
    live.push_back(c);
  }

  if (!fs::exists(dataset_dir + "/imu0/data.csv")) {
    sim::DatasetWriter writer(dataset_dir, sim::DatasetInfo{}, sim::scenarioCalibration(scenario));
    const sim::FlightRecord flight = sim::flyScenario(scenario, writer);
    for (const sim::GroundTruthState& g : flight.ground_truth) writer.addGroundTruth(g);
    writer.finish();
    sim::writeDatasetInfo(dataset_dir, sim::datasetInfo(scenario, flight));
    std::printf("  recorded %s in %.1f s wall\n", dataset_dir.c_str(), flight.wall_s);
  }

  std::vector<Cost> reading, decoding, replay;
  std::vector<std::vector<double>> per_config(configs.size());
  double duration_s = 0;
  for (int r = 0; r < repeats; ++r) {
    std::unique_ptr<sim::DatasetReader> reader;
    reading.push_back(measure([&] { reader = std::make_unique<sim::DatasetReader>(dataset_dir); }));
    duration_s = reader->info().duration_s.value_or(0.0);
    NullSink null;
    decoding.push_back(measure([&] { reader->play(null); }));
    // the replay as radvio replay times it: read and check the dataset, play it, join the threads
    std::unique_ptr<sim::RunPipeline> pipeline;
    replay.push_back(measure([&] {
      const sim::DatasetReader dataset(dataset_dir);
      pipeline = std::make_unique<sim::RunPipeline>(configs, dataset.calibration(),
                                                        scenario.estimator, jobs);
      dataset.play(*pipeline);
      pipeline->finish();
    }));
    for (size_t i = 0; i < configs.size(); ++i) {
      for (const sim::SinkStats& s : pipeline->fanOut().stats()) {
        if (s.name == configs[i]) per_config[i].push_back(estimatorCpuS(s));
      }
    }
    std::printf("  replay %d: %.2f s wall, %.2f s CPU, load %s\n", r, replay.back().wall_s,
                replay.back().cpu_s, load().c_str());
  }

  const Cost read_m = median(reading), decode_m = median(decoding), replay_m = median(replay);
  std::printf("replay breakdown (median of %d, CPU s): read + check CSVs and PNG headers %.2f, "
              "decode images (play into a null sink) %.2f",
              repeats, read_m.cpu_s, decode_m.cpu_s);
  for (size_t i = 0; i < configs.size(); ++i) {
    std::vector<Cost> c;
    for (double x : per_config[i]) c.push_back({x, x});
    std::printf(", %s %.2f", configs[i].c_str(), per_config[i].empty() ? 0.0 : median(c).cpu_s);
  }
  std::printf("\n");
  const double mb = folderBytes(dataset_dir) / 1e6;
  std::printf("dataset: %.1f MB for %.1f s of flight: %.1f MB per minute\n", mb, duration_s,
              duration_s > 0 ? mb / (duration_s / 60.0) : 0.0);
  if (!live.empty()) {
    const Cost live_m = median(live);
    std::printf("live run %.1f s wall, %.1f s CPU; replay %.2f s wall, %.2f s CPU: replay is "
                "%.1fx faster by wall time, %.1fx by CPU time (%.1f s flown)\n",
                live_m.wall_s, live_m.cpu_s, replay_m.wall_s, replay_m.cpu_s,
                live_m.wall_s / replay_m.wall_s, live_m.cpu_s / replay_m.cpu_s, flown_s);
  }
  return 0;
}
