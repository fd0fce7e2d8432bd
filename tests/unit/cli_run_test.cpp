// The sweep side of `vlmfig run` and `vlmfig merge` through the real CLI:
// sharding, threads, warnings and --strict, resume after a kill, progress,
// --version and --help. The reference for every byte comparison is the
// plain, uninterrupted, single-shard run of the same case.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "cli_process.hpp"
#include "vlmfig/io/diff.hpp"
#include "vlmfig/io/sweep.hpp"
#include "vlmfig/io/writers.hpp"
#include "vlmfig/model.hpp"
#include "test_util.hpp"
#include "../support/scratch.hpp"

namespace fs = std::filesystem;

namespace {
using vlmfig_test::Cli;
using vlmfig_test::q;
using vlmfig_test::slurp;
using vlmfig_test::write;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = vlmfig_test::process_scratch() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Cli run(const std::string& args, const fs::path& dir) {
  return vlmfig_test::run_sh(std::string("'") + VLMFIG_CLI + "' " + args, dir);
}

// 3 heights x 3 alphas, flat wake: fast, and 9 points split unevenly by 2
// and 4 shards.
// The reference's default lattice (24 x 24 cosine): a coarser one warns on
// stderr, which these tests read for other messages.
const char* kSmall = R"(
title = "small sweep"
[planform]
leading_edge_sweep_deg = 70.0
[wake]
model = "flat"
[flight]
alpha_deg = [5.0, 10.0, 15.0]
height_over_span = [0.3, 0.6, 1.2]
)";

std::size_t lines_in(const fs::path& p) {
  const std::string s = slurp(p);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}
}  // namespace

TEST(CliSweep, ShardsMergeToTheUnshardedBytes) {
  const fs::path d = fresh_dir("shards");
  const fs::path c = write(d / "case.toml", kSmall);
  ASSERT_EQ(run("run " + q(c) + " -o " + q(d / "full.json"), d).status, 0);
  ASSERT_EQ(run("run " + q(c) + " --format csv -o " + q(d / "full.csv"), d).status, 0);
  const std::string full = slurp(d / "full.json");
  EXPECT_EQ(nlohmann::json::parse(full).at("points").size(), 9u);
  for (int n : {1, 2, 3, 4}) {
    std::string files;
    std::size_t points = 0;
    for (int k = n; k >= 1; --k) {  // any order
      const fs::path s = d / ("s" + std::to_string(k) + "of" + std::to_string(n) + ".json");
      const Cli r = run("run " + q(c) + " --shard " + std::to_string(k) + "/" + std::to_string(n) + " -o " + q(s), d);
      ASSERT_EQ(r.status, 0) << r.err;
      const auto j = nlohmann::json::parse(slurp(s));
      EXPECT_EQ(j.at("shard").at("total_points"), 9);
      for (const auto& p : j.at("points")) EXPECT_EQ(p.at("index").get<int>() % n, k - 1);  // documented rule
      points += j.at("points").size();
      files += " " + q(s);
    }
    EXPECT_EQ(points, 9u);
    const Cli m = run("merge" + files + " -o " + q(d / "merged.json"), d);
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(slurp(d / "merged.json"), full) << n << " shards";
    const Cli csv = run("merge" + files + " --format csv", d);
    ASSERT_EQ(csv.status, 0) << csv.err;
    EXPECT_EQ(csv.out, slurp(d / "full.csv")) << n << " shards";
  }
  fs::remove_all(d);
}

TEST(CliSweep, BadMergesAndShardsAreRefused) {
  const fs::path d = fresh_dir("badmerge");
  const fs::path c = write(d / "case.toml", kSmall);
  std::string other_text = kSmall;
  other_text.replace(other_text.find("15.0"), 4, "16.0");  // a different case, same size
  const fs::path other = write(d / "other.toml", other_text);
  for (int k = 1; k <= 3; ++k) {
    ASSERT_EQ(
        run("run " + q(c) + " --shard " + std::to_string(k) + "/3 -o " + q(d / ("s" + std::to_string(k))), d).status,
        0);
    ASSERT_EQ(run("run " + q(other) + " --shard " + std::to_string(k) + "/3 -o " + q(d / ("o" + std::to_string(k))), d)
                  .status,
              0);
  }
  ASSERT_EQ(run("run " + q(c) + " -o " + q(d / "full.json"), d).status, 0);
  const fs::path out = d / "merged.json";
  struct Bad {
    std::string files, message;
  };
  const std::vector<Bad> bad = {
      {"s1 s2", "3 of 9 points missing (indices 2 5 8); missing shards: 3/3"},
      {"s1 s2 s3 s2", "shard 2/3 given twice"},
      {"s1 o2 s3", "differs from"},
      {"full.json", "not a shard output"},
      {"s1 nonexistent", "nonexistent: cannot open file"},
  };
  for (const auto& b : bad) {
    std::string files;
    std::istringstream is(b.files);
    for (std::string f; is >> f;) files += " " + q(d / f);
    const Cli r = run("merge" + files + " -o " + q(out), d);
    EXPECT_EQ(r.status, 2) << b.files << "\n" << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.files << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << b.files;
  }
  const Cli s = run("run " + q(c) + " --shard 4/3", d);
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("--shard = '4/3': must be K/N with integers 1 <= K <= N"), std::string::npos) << s.err;
  const Cli f = run("run " + q(c) + " --shard 1/3 --format csv", d);
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("--shard needs --format json"), std::string::npos) << f.err;
  fs::remove_all(d);
}

TEST(CliSweep, ThreadCountDoesNotChangeTheBytes) {
  const fs::path d = fresh_dir("threads");
  // Relaxed wake in ground effect: the parallel influence and wake loops.
  const fs::path c = write(d / "case.toml", R"(
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 6
spanwise = 6
[flight]
alpha_deg = [10.0, 20.0]
height_over_span = 0.4
)");
  const Cli one = run("run " + q(c) + " --threads 1 --quiet", d);
  const Cli two = run("run " + q(c) + " --threads 2 --quiet", d);
  const Cli all = run("run " + q(c) + " --quiet", d);
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(nlohmann::json::parse(one.out).at("points").size(), 2u);
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(one.out, all.out);
  const Cli neg = run("run " + q(c) + " --threads -1", d);
  EXPECT_EQ(neg.status, 2) << neg.err;
  EXPECT_NE(neg.err.find("--threads"), std::string::npos) << neg.err;
  fs::remove_all(d);
}

TEST(CliSweep, UnconvergedWakeWarnsAndStrictExitsThreeAfterWriting) {
  const fs::path d = fresh_dir("strict");
  // Two solves cannot settle a relaxed wake at 20 deg in ground effect.
  const fs::path c = write(d / "case.toml", R"(
[planform]
leading_edge_sweep_deg = 70.0
[wake]
max_iterations = 2
[flight]
alpha_deg = [20.0]
height_over_span = [0.3]
)");
  const Cli r = run("run " + q(c), d);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto p = nlohmann::json::parse(r.out).at("points").at(0);
  ASSERT_FALSE(p.at("wake").at("converged").get<bool>());
  EXPECT_EQ(p.at("wake").at("iterations"), 2);
  EXPECT_NE(r.err.find("warning: point 0 (alpha 20 deg, h/b 0.3, flaps none): relaxed wake not converged in 2 "
                       "iterations"),
            std::string::npos)
      << r.err;
  const fs::path out = d / "r.json";
  const Cli s = run("run " + q(c) + " --strict -o " + q(out), d);
  EXPECT_EQ(s.status, 3) << s.err;
  EXPECT_EQ(slurp(out), r.out);  // written before failing
  EXPECT_FALSE(fs::exists(d / "r.json.partial"));
  const Cli quiet = run("run " + q(c) + " --strict --quiet", d);
  EXPECT_EQ(quiet.status, 3);
  EXPECT_EQ(quiet.err, "");
  fs::remove_all(d);
}

TEST(CliSweep, FlatWakeIsNotAConvergenceFailure) {
  const fs::path d = fresh_dir("flat");
  const fs::path c = write(d / "case.toml", kSmall);
  const Cli r = run("run " + q(c) + " --strict", d);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& p : j.at("points")) EXPECT_EQ(p.at("wake").at("model"), "flat");
  // The condition estimate and its thresholds are in the output.
  EXPECT_EQ(j.at("rcond_thresholds").at("warn_below").get<double>(), 1e-10);
  EXPECT_EQ(j.at("rcond_thresholds").at("error_below").get<double>(), 1e-14);
  for (const auto& p : j.at("points")) {
    EXPECT_GT(p.at("rcond").get<double>(), 1e-10);  // a well-posed 4 x 4 lattice
    EXPECT_LE(p.at("rcond").get<double>(), 1.0);    // 1 / (|A| |A^-1|) <= 1
  }
  fs::remove_all(d);
}

namespace {
// 2 heights x 10 alphas on a 10 x 8 lattice with the relaxed wake: about
// 20 ms a point, so a kill after the second point (detected within ~2 ms)
// lands mid-sweep, 18 points (~0.4 s) before the end.
const char* kSlow = R"(
title = "resume test"
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 10
spanwise = 8
[flight]
alpha_deg = [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0]
height_over_span = [0.5, 1.0]
)";
}  // namespace

TEST(CliSweep, KilledRunResumesToTheSameBytes) {
  const fs::path d = fresh_dir("resume");
  const fs::path c = write(d / "case.toml", kSlow);
  const Cli ref = run("run " + q(c) + " --quiet -o " + q(d / "ref.json"), d);
  ASSERT_EQ(ref.status, 0) << ref.err;
  const std::string expected = slurp(d / "ref.json");

  const fs::path out = d / "r.json", journal = d / "r.json.partial";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(VLMFIG_CLI, VLMFIG_CLI, "run", c.c_str(), "--quiet", "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once the journal holds the header and two points.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!(fs::exists(journal) && lines_in(journal) >= 3) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  int st = 0;
  ::waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st)) << "the run finished before it was killed; make kSlow slower";
  EXPECT_FALSE(fs::exists(out)) << "a killed run must not leave an output file";
  const std::size_t kept = lines_in(journal) - 1;
  EXPECT_GE(kept, 2u);
  EXPECT_LT(kept, 20u);

  // Without --resume the journal is not silently overwritten.
  const Cli again = run("run " + q(c) + " -o " + q(out), d);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("exists (an interrupted run): pass --resume"), std::string::npos) << again.err;

  const Cli res = run("run " + q(c) + " --resume -o " + q(out), d);
  ASSERT_EQ(res.status, 0) << res.err;
  EXPECT_NE(res.err.find("resuming from " + journal.string() + ": " + std::to_string(kept) + " points already done"),
            std::string::npos)
      << res.err;
  EXPECT_EQ(slurp(out), expected);
  EXPECT_FALSE(fs::exists(journal));
  // Nothing else is left: the killed run's output temporary was cleaned up.
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(d)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"case.toml", "r.json", "ref.json"}));
  fs::remove_all(d);
}

TEST(CliSweep, ResumeFromAPreparedJournalWithATornLine) {
  const fs::path d = fresh_dir("journal");
  const fs::path c = write(d / "case.toml", kSmall);
  ASSERT_EQ(run("run " + q(c) + " -o " + q(d / "ref.json"), d).status, 0);
  const std::string expected = slurp(d / "ref.json");
  const auto ref = nlohmann::json::parse(expected);
  // The journal a run killed after points 0, 1, 2 and while writing point 3
  // would leave (header, three complete lines, a torn fourth).
  nlohmann::json header = nlohmann::json::parse(vlmfig::io::journal_header_line(
      {ref.at("case_fingerprint").get<std::string>(), std::nullopt, 9}));
  std::string text = header.dump() + "\n";
  auto line = [&](int i) { return vlmfig::io::journal_point_line(vlmfig::io::point_from_json(ref.at("points").at(i))); };
  for (int i = 0; i < 3; ++i) text += line(i) + "\n";
  const std::string torn = line(3);
  text += torn.substr(0, torn.size() / 2);
  const fs::path out = d / "r.json";
  write(d / "r.json.partial", text);
  const Cli r = run("run " + q(c) + " --resume -o " + q(out), d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("3 points already done (an incomplete last line dropped)"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out), expected);
  EXPECT_FALSE(fs::exists(d / "r.json.partial"));

  // A journal of another case is refused (exit 2, no output).
  header["case_fingerprint"] = "fnv1a64:0000000000000000";
  write(d / "r.json.partial", header.dump() + "\n");
  fs::remove(out);
  const Cli m = run("run " + q(c) + " --resume -o " + q(out), d);
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("written for case fingerprint fnv1a64:0000000000000000"), std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(out));
  // A journal of another shard is refused.
  header["case_fingerprint"] = ref.at("case_fingerprint");
  write(d / "r.json.partial", header.dump() + "\n");
  const Cli sh = run("run " + q(c) + " --shard 1/2 --resume -o " + q(out), d);
  EXPECT_EQ(sh.status, 2);
  EXPECT_NE(sh.err.find("written for shard none of 9 points, this run is shard 1/2"), std::string::npos) << sh.err;
  // --resume needs a file.
  const Cli so = run("run " + q(c) + " --resume", d);
  EXPECT_EQ(so.status, 2);
  EXPECT_NE(so.err.find("--resume needs -o FILE"), std::string::npos) << so.err;
  // --resume without a journal computes everything.
  fs::remove(d / "r.json.partial");
  const Cli fresh = run("run " + q(c) + " --resume -o " + q(out), d);
  EXPECT_EQ(fresh.status, 0) << fresh.err;
  EXPECT_EQ(slurp(out), expected);
  fs::remove_all(d);
}

TEST(CliSweep, ProgressOnRequestOnly) {
  const fs::path d = fresh_dir("progress");
  const fs::path c = write(d / "case.toml", kSmall);
  const Cli p = run("run " + q(c) + " --progress", d);  // stderr is a file here, not a terminal
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_NE(p.err.find("vlmfig: 9/9 points (100%), "), std::string::npos) << p.err;
  EXPECT_TRUE(std::regex_search(p.err, std::regex("points/s, [0-9]+:[0-9]{2}:[0-9]{2} left"))) << p.err;
  const Cli n = run("run " + q(c), d);
  EXPECT_EQ(n.err, "");  // not a terminal: quiet by default
  const Cli s = run("run " + q(c) + " --progress --quiet", d);
  EXPECT_EQ(s.err, "");
  EXPECT_EQ(p.out, n.out);
  fs::remove_all(d);
}

// --progress inside a relaxed point: one line per wake pass with its
// residual, checked against the result the same run writes: the passes of
// each point are numbered 1..wake.iterations, the last pass's residual is
// wake.residual_deg (printed with %.3g) and "converged" marks the last pass
// exactly when wake.converged. Point 0 (free air) converges in 6 passes in
// the reference variant; point 1 (h/b 0.1) needs more and stops unconverged
// at the cap max_iterations = 6 (with the 0.1 root-chord node spacing the
// reference used before its spacing followed the trailing edge's height).
TEST(CliSweep, ProgressPrintsTheResidualOfEveryWakePass) {
  const fs::path d = fresh_dir("progress_wake");
  const fs::path c = write(d / "case.toml", R"(
title = "relaxed progress"
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 5
spanwise = 4
spacing = "uniform"
[wake]
model = "relaxed"
max_iterations = 6
node_spacing = 0.1
[flight]
alpha_deg = 10.0
height_over_span = ["free", 0.1]
[model]
variant = "reference"
)");
  const Cli p = run("run " + q(c) + " --progress --format json", d);  // stderr is a file: a line per pass
  ASSERT_EQ(p.status, 0) << p.err;
  const nlohmann::json r = nlohmann::json::parse(p.out);
  ASSERT_EQ(r.at("points").size(), 2u);
  const std::regex line_re(
      R"(point ([0-9]+): wake pass ([0-9]+)/([0-9]+): residual ([^ ]+) deg \(tolerance 0\.01\)(, converged)? \()");
  std::vector<std::vector<std::smatch>> passes(2);
  std::istringstream err(p.err);
  std::vector<std::string> lines;
  for (std::string l; std::getline(err, l);) lines.push_back(l);
  for (const std::string& l : lines) {
    std::smatch m;
    if (!std::regex_search(l, m, line_re)) continue;
    const std::size_t i = std::stoul(m[1].str());
    ASSERT_LT(i, 2u) << l;
    passes[i].push_back(m);
  }
  bool some_converged = false, some_capped = false;
  for (std::size_t i = 0; i < 2; ++i) {
    const nlohmann::json& w = r.at("points")[i].at("wake");
    const int iterations = w.at("iterations").get<int>();
    const bool converged = w.at("converged").get<bool>();
    some_converged = some_converged || converged;
    some_capped = some_capped || !converged;
    ASSERT_EQ(passes[i].size(), static_cast<std::size_t>(iterations)) << "point " << i << "\n" << p.err;
    for (int k = 0; k < iterations; ++k) {
      const std::smatch& m = passes[i][static_cast<std::size_t>(k)];
      EXPECT_EQ(std::stoi(m[2].str()), k + 1) << m[0];
      EXPECT_EQ(m[3].str(), "6") << m[0];  // wake.max_iterations
      EXPECT_EQ(m[5].matched, converged && k + 1 == iterations) << m[0];
    }
    char last[32];
    std::snprintf(last, sizeof last, "%.3g", w.at("residual_deg").get<double>());
    EXPECT_EQ(passes[i].back()[4].str(), last) << "point " << i;
  }
  // The case exercises both endings (the expectations above are not vacuous).
  EXPECT_TRUE(some_converged && some_capped) << p.out;
  // Without --progress (stderr not a terminal) no pass is shown; a flat wake
  // has no passes to show.
  const Cli quiet = run("run " + q(c) + " --format json", d);
  EXPECT_EQ(quiet.err.find("wake pass"), std::string::npos) << quiet.err;
  EXPECT_EQ(quiet.out, p.out);
  const fs::path flat = write(d / "flat.toml", kSmall);
  const Cli f = run("run " + q(flat) + " --progress", d);
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_EQ(f.err.find("wake pass"), std::string::npos) << f.err;
  fs::remove_all(d);
}

// --variant X: the preset first, then the case's own [model] switches (the
// example sets leading_edge_cranks_used = true, which the legacy preset
// leaves false); the result records every switch it ran with.
TEST(CliVariant, PresetFirstThenTheCasesOwnSwitchesAndTheResultRecordsThem) {
  const fs::path d = fresh_dir("variant_override");
  const std::string example = slurp(fs::path(VLMFIG_EXAMPLES_DIR) / "cranked_leading_edge_flap.toml");
  ASSERT_NE(example.find("[model]\nleading_edge_cranks_used = true\n"), std::string::npos)
      << "the example no longer sets the switch this test is about";
  const fs::path over = write(d / "case.toml", example);
  std::string explicit_text = example;
  explicit_text.replace(explicit_text.find("[model]\n"), 8, "[model]\nvariant = \"legacy\"\n");
  const fs::path expl = write(d / "explicit.toml", explicit_text);
  const Cli a = run("run " + q(over) + " --variant legacy --quiet -o " + q(d / "a.json"), d);
  const Cli b = run("run " + q(expl) + " --quiet -o " + q(d / "b.json"), d);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = vlmfig::io::read_result_file((d / "a.json").string());
  const auto jb = vlmfig::io::read_result_file((d / "b.json").string());
  vlmfig::Model want = vlmfig::model_preset(vlmfig::Variant::legacy);
  want.leading_edge_cranks_used = true;
  ASSERT_TRUE(ja.contains("model")) << "the result does not record its switches";
  EXPECT_EQ(ja["model"], vlmfig::io::model_json(want)) << ja["model"].dump(1);
  EXPECT_EQ(ja["variant"], "legacy");
  // --variant legacy on the case = variant = "legacy" written in the case.
  vlmfig::io::DiffOptions o;
  o.ignore = {"case_fingerprint"};  // hashes the case file's bytes, which differ by the variant line
  const auto diff = vlmfig::io::diff_results(jb, ja, o);
  EXPECT_TRUE(diff.equal()) << vlmfig::io::format_diff(diff, "variant in the case", "--variant legacy", o);
  // The switch changes the numbers here (else the comparison above proves nothing).
  std::string plain_text = explicit_text;
  const std::string sw = "leading_edge_cranks_used = true\n";
  const std::string head = "[model]\nvariant = \"legacy\"\n";
  plain_text.erase(plain_text.find(head + sw) + head.size(), sw.size());
  ASSERT_EQ(plain_text.find("\n" + sw), std::string::npos) << plain_text;
  const fs::path plain = write(d / "plain.toml", plain_text);
  const Cli c = run("run " + q(plain) + " --quiet -o " + q(d / "c.json"), d);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_FALSE(vlmfig::io::diff_results(jb, vlmfig::io::read_result_file((d / "c.json").string()), o).equal());
  fs::remove_all(d);
}

TEST(CliInfo, VersionNamesProjectVersionAndRevision) {
  const fs::path d = fresh_dir("version");
  // The project VERSION from the top-level CMakeLists.txt.
  const std::string cmake = slurp(fs::path(VLMFIG_EXAMPLES_DIR).parent_path() / "CMakeLists.txt");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(cmake, m, std::regex(R"(project\(vlmfig VERSION ([0-9.]+))")));
  const Cli r = run("--version", d);
  EXPECT_EQ(r.status, 0);
  // git describe --always --dirty: a tag form, an abbreviated hash, or unknown.
  EXPECT_TRUE(std::regex_match(r.out, std::regex("vlmfig " + std::regex_replace(m[1].str(), std::regex("\\."), "\\.") +
                                                 " \\(git ([0-9A-Za-z._-]+|unknown)\\)\n")))
      << r.out;
  fs::remove_all(d);
}

TEST(CliInfo, EverySubcommandHelpListsItsOptions) {
  const fs::path d = fresh_dir("help");
  const Cli top = run("--help", d);
  ASSERT_EQ(top.status, 0);
  for (const char* sub : {"run", "merge", "diff", "namelist"}) EXPECT_NE(top.out.find(sub), std::string::npos) << sub;
  EXPECT_NE(top.out.find("--version"), std::string::npos);
  // Every subcommand of the list answers --help with its options.
  const auto subs_at = top.out.find("Subcommands:");
  ASSERT_NE(subs_at, std::string::npos) << top.out;
  std::istringstream is(top.out.substr(subs_at));
  std::string line;
  std::getline(is, line);
  int seen = 0;
  while (std::getline(is, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, std::regex("^  ([a-z][a-z-]*)\\s"))) continue;
    const Cli h = run(m[1].str() + " --help", d);
    EXPECT_EQ(h.status, 0) << m[1];
    EXPECT_NE(h.out.find("Options:"), std::string::npos) << m[1];
    ++seen;
  }
  EXPECT_GE(seen, 6);  // run namelist diff merge report variants (+ others' subcommands)
  const Cli r = run("run --help", d);
  for (const char* opt :
       {"--format", "--output", "--variant", "--solver", "--threads", "--shard", "--resume", "--strict", "--progress",
        "--quiet", "=json", "=modern", "=0", "degrees", "case's unit", "index % N == K-1", "rcond < 1e-10"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt << "\n" << r.out;
  const Cli mg = run("merge --help", d);
  for (const char* opt : {"--output", "--format", "=json", "shards"})
    EXPECT_NE(mg.out.find(opt), std::string::npos) << opt << "\n" << mg.out;
  fs::remove_all(d);
}
