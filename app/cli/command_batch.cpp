// mocapblend batch PROJECT [TAKE...] --out DIR [-j N] [--format csv,anim,json,...] [solver options]
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <new>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "command.h"
#include "command_spec.h"
#include "engine/core/printable.h"
#include "engine/export/take_output.h"
#include "engine/io/file_transaction.h"
#include "engine/io/take_io.h"
#include "engine/project/project.h"
#include "engine/project/take_lookup.h"
#include "engine/solve/fit_report.h"
#include "engine/solve/region_rig_cache.h"
#include "engine/solve/retarget.h"
#include "engine/solve/retarget_warnings.h"
#include "engine/solve/take_weights.h"
#include "progress_bar.h"
#include "solver_options.h"

namespace cli {
namespace {

struct Format {
  std::string name;      // as given: csv, anim, livelink, ...
  std::string extension; // of the output file: .csv, .anim, .livelink.csv
  bool livelink = false;
};

struct TakeResult {
  std::filesystem::path take;
  std::string base; // output file name without the extension
  bool ok = false;
  std::string error;
  engine::RetargetSummary summary;
  std::vector<std::string> reports, warnings;
};

// Output base names: the take's stem, or <stem>_<ext> for takes whose stems collide.
std::vector<std::string> outputBases(const std::vector<std::filesystem::path>& takes) {
  std::map<std::string, int> stems;
  for (const auto& t : takes)
    ++stems[t.stem().string()];
  std::vector<std::string> bases;
  std::set<std::string> used;
  for (const auto& t : takes) {
    std::string base = t.stem().string();
    if (stems[base] > 1) {
      std::string ext = t.extension().string();
      if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
      base += "_" + ext;
    }
    // the same file listed twice (or stems that still collide) keeps apart by a counter
    std::string unique = base;
    for (int n = 2; !used.insert(unique).second; ++n)
      unique = base + "_" + std::to_string(n);
    bases.push_back(unique);
  }
  return bases;
}

int runBatch(const Arguments& args) {
  // formats
  std::vector<Format> formats;
  {
    std::stringstream list(args.value("--format").value_or("csv"));
    std::string name;
    std::set<std::string> seen;
    while (std::getline(list, name, ',')) {
      for (auto& c : name)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (name.empty() || !seen.insert(name).second) continue;
      Format f{name, "." + name, false};
      if (name == "livelink") f = {name, ".livelink.csv", true};
      engine::TakeOutputOptions check;
      check.livelink = f.livelink;
      if (const engine::Status s = engine::checkOutput("take" + f.extension, check); !s)
        return fail("batch: --format: \"" + name + "\": " + s.message); // the format, not the dummy file name
      formats.push_back(f);
    }
    if (formats.empty()) return fail("batch: --format lists no format");
  }

  // solver options, as retarget takes them
  engine::RetargetOverrides overrides;
  std::string problem;
  std::optional<double> tolerance, jobs_value;
  if (!parseSolverOptions(args, overrides, problem) || !args.number("--tolerance", tolerance, problem) ||
      !args.number("-j", jobs_value, problem))
    return fail("batch: " + problem);
  if (tolerance && *tolerance < 0.0) return fail("batch: --tolerance must be >= 0");
  // range first: casting 1e10 or 18446744073709551615 to int is undefined
  if (jobs_value && (*jobs_value < 1.0 || *jobs_value > 1024.0 || *jobs_value != std::floor(*jobs_value)))
    return fail("batch: -j expects a whole number from 1 to 1024");
  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  // a TAKE may be a path or the name of one of the project's takes; one that names nothing stays as given, so its
  // row in the table says the file is missing and the other takes still run
  std::vector<std::filesystem::path> takes;
  const std::vector<std::filesystem::path> known = engine::projectTakes(project);
  for (auto word = args.positionals().begin() + 1; word != args.positionals().end(); ++word) {
    engine::TakeLookup found{*word};
    (void)engine::findTake(project, known, *word, engine::TakeScope::any_file, "TAKE", found);
    takes.push_back(found.path);
  }
  if (takes.empty()) takes = project.takes;
  if (takes.empty()) return fail(project.file.string() + ": takes: the project lists no takes; pass TAKE files");
  const std::filesystem::path out_dir(*args.value("--out")); // required by the spec
  // every good take's outputs are one set, committed together at the end (engine::FileTransaction): a failed or
  // killed batch leaves the previous outputs, never some takes new and some old, and no empty output folder
  engine::FileTransaction tx;
  if (auto s = tx.begin(out_dir); !s) return fail(s.file + ": cannot create the output folder: " + s.message);
  std::mutex tx_mutex;

  engine::TakeCache cache;
  engine::RetargetSetup setup;
  if (auto s = engine::prepareRetarget(project, overrides, cache, setup); !s) return fail(s);

  const int take_count = static_cast<int>(takes.size());
  const int hardware = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int jobs = std::min(take_count, jobs_value ? static_cast<int>(*jobs_value) : hardware);
  // each job's solve gets its share of the cores, so -j does not oversubscribe them
  const int solve_threads = std::max(1, hardware / jobs);
  const std::vector<std::string> bases = outputBases(takes);
  std::vector<TakeResult> results(static_cast<size_t>(take_count));
  engine::RegionRigCache rigs;
  std::mutex progress_mutex;
  std::vector<double> done(static_cast<size_t>(take_count), 0.0);
  std::optional<ProgressBar> bar(std::in_place, "batch");
  const auto report = [&](int t, double fraction) {
    std::lock_guard<std::mutex> lock(progress_mutex);
    done[static_cast<size_t>(t)] = fraction;
    double sum = 0.0;
    for (double d : done)
      sum += d;
    bar->update(sum / take_count);
  };

  const auto solveAndWrite = [&](int t, std::vector<std::filesystem::path>& written) {
    TakeResult& r = results[static_cast<size_t>(t)];
    testFault("batch:" + r.take.filename().string());
    engine::Take take;
    if (auto s = engine::readTake(r.take, take); !s) {
      r.error = s.text();
      return;
    }
    engine::TakeWeights weights;
    // the solve is most of the work: it reports 0..0.9, the writers the rest
    if (auto s = engine::solveTakeWeights(
            setup, project, take, r.take.string(), weights, [&](double f) { report(t, 0.9 * f); }, solve_threads);
        !s) {
      r.error = s.text();
      return;
    }
    r.summary = weights.summary;
    for (auto& w : engine::takeHeadWarnings(setup, take, r.take.string(), r.summary))
      r.warnings.push_back(w);
    take = engine::Take(); // freed before the writers build their output: the peak stays near the solve's
    for (const Format& f : formats) {
      engine::TakeOutputOptions options;
      options.livelink = f.livelink;
      options.rigs = &rigs;
      if (f.name == "anim" || f.name == "json") options.tolerance = tolerance;
      const std::filesystem::path file = out_dir / (r.base + f.extension);
      std::filesystem::path staged;
      {
        std::lock_guard<std::mutex> lock(tx_mutex);
        staged = tx.stage(file);
      }
      written.push_back(staged);
      std::string line;
      if (auto s = engine::writeWeightsOutput(project, weights, staged, options, line, &r.warnings); !s) {
        s.file = file.string();
        r.error = s.text();
        return;
      }
      if (!line.empty()) r.reports.push_back(file.filename().string() + ": " + line);
    }
    r.ok = true;
  };
  // One take's failure, whatever it is (a bad file, an exception, no memory), fails that take alone.
  const auto runTake = [&](int t) {
    TakeResult& r = results[static_cast<size_t>(t)];
    r.take = takes[static_cast<size_t>(t)];
    r.base = bases[static_cast<size_t>(t)];
    std::vector<std::filesystem::path> written;
    try {
      solveAndWrite(t, written);
    } catch (const std::bad_alloc&) {
      r.ok = false;
      r.error = r.take.string() + ": out of memory";
    } catch (const std::exception& e) {
      r.ok = false;
      r.error = r.take.string() + ": internal error: " + e.what();
    } catch (...) {
      r.ok = false;
      r.error = r.take.string() + ": internal error: unknown exception";
    }
    if (!r.ok) {
      std::error_code remove_error;
      for (const auto& w : written) // no half-exported take: its staged files (and a .gltf's .bin) are dropped
        if (!w.empty()) std::filesystem::remove_all(w.parent_path(), remove_error);
    }
    report(t, 1.0);
  };

  std::atomic<int> next{0};
  const auto worker = [&] {
    for (int t = next++; t < take_count; t = next++)
      runTake(t);
  };
  {
    std::vector<std::thread> threads;
    for (int j = 1; j < jobs; ++j)
      threads.emplace_back(worker);
    worker();
    for (auto& th : threads)
      th.join();
  }
  bar.reset(); // ends the bar's line before the table
  bool any_ok = false;
  for (const auto& r : results)
    any_ok = any_ok || r.ok;
  if (any_ok) {
    if (auto s = tx.commit(); !s) {
      for (auto& r : results)
        if (r.ok) {
          r.ok = false;
          r.error = s.text();
        }
    }
  }

  for (const auto& w : engine::setupWarnings(project, setup))
    warn(project.file.string() + ": " + w);
  int failed = 0;
  for (const auto& r : results) {
    for (const auto& w : r.warnings)
      warn(w);
    if (!r.ok) {
      ++failed;
      std::fprintf(stderr, "mocapblend: error: %s (skipped)\n", engine::printable(r.error).c_str());
    }
  }
  for (const auto& r : results)
    for (const auto& line : r.reports)
      std::printf("%s\n", engine::printable(line).c_str());
  size_t width = 4;
  for (const auto& r : results)
    width = std::max(width, engine::printable(r.take.filename().string()).size());
  std::printf("%-*s  %8s  %8s  %13s  %17s  %s\n", static_cast<int>(width), "take", "frames", "unsolved",
              "residual (mm)", "head fit (mm)", "result");
  for (const auto& r : results) {
    const std::string name = engine::printable(r.take.filename().string());
    // the head-marker RMS after alignment, median/max over the take's frames ("-" without head markers)
    std::string head = "-";
    if (r.ok && !r.summary.head_rms.empty()) {
      const engine::HeadFitStats stats = engine::headFitStats(r.summary.head_rms);
      char text[48];
      std::snprintf(text, sizeof(text), "%.2f/%.2f", stats.median_mm, stats.max_mm);
      head = text;
    }
    if (r.ok)
      std::printf("%-*s  %8d  %8d  %13.4f  %17s  ok: %s.*\n", static_cast<int>(width), name.c_str(), r.summary.frames,
                  r.summary.unsolved_frames, r.summary.mean_fit_rms, head.c_str(),
                  engine::printable((out_dir / r.base).string()).c_str());
    else
      std::printf("%-*s  %8s  %8s  %13s  %17s  FAILED\n", static_cast<int>(width), name.c_str(), "-", "-", "-", "-");
  }
  std::printf("(residual: the weighted marker fit |S w - t|, mean over the region-frames whose region weights a "
              "present marker;\n head fit: the head markers' RMS distance after rigid alignment, median/max over the "
              "frames)\n");
  for (const auto& r : results)
    if (r.ok && setup.regionCount() > 1)
      std::printf("%s: %s\n", engine::printable(r.take.filename().string()).c_str(),
                  engine::fitReport(r.summary, setup.region_names).c_str());
  std::printf("%d of %d takes written to %s\n", take_count - failed, take_count,
              engine::printable(out_dir.string()).c_str());
  return failed > 0 ? 1 : 0;
}

} // namespace

const CommandSpec kBatch{
    .name = "batch",
    .synopsis = "batch PROJECT [TAKE...] --out DIR",
    .summary = "retarget many takes in parallel, in several formats",
    .usage = R"(usage: mocapblend batch PROJECT [TAKE...] --out DIR [-j N] [--format F,F,...] [--mode localized|global]
                        [--constraint simplex|box] [--damping X] [--smoothing X]
                        [--regularization relative|absolute] [--min-influence X] [--tolerance X])",
    .help = withSolverOptionsHelp(
        R"(Retargets many takes in parallel (the project's basis and masks are set up once) and writes each take's
result to DIR/<take name>.<format>, one file per format. A TAKE is a path, or the file name or stem of one of
the project's takes; without TAKE, every take the project lists.
  --out DIR       the output folder (created if needed)
  -j N            takes solved at the same time (default: the number of cores)
  --format F,...  csv (default), anim, json, livelink (a Live Link Face CSV, <take>.livelink.csv), and any
                  other extension `retarget --out` accepts (glb, gltf)
  --tolerance X   key reduction for anim and json (see mocapblend retarget --help)
)",
        R"(A take that cannot be read or solved is reported and skipped (its
files from this run are removed); the others go on. A table of frames, unsolved frames and mean marker
residual (mm, over the regions that weight a marker) per take ends the run, with each region's residual.
Exits 1 if any take failed. Takes whose file names share a stem (performance.c3d, performance.trc) are
written as <stem>_<ext> (performance_c3d.csv, ...).
)"),
    .positionals = {.max = kAnyCount, .label = "a PROJECT", .points_to_help = true},
    .with_value = withSolverOptions({"-j", "--format", "--tolerance"}),
    .required = {"--out DIR"},
    .run = runBatch,
};

} // namespace cli
