// Issue 26 through the real CLI: nothing lost, nothing overwritten, nothing
// silently wrong. Temporaries never follow planted links, a piped case is
// fingerprinted from the bytes parsed, -o never names an input, journal and
// shard records are checked, --solver fortran obeys signals, and results do
// not depend on any thread setting.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "cli_process.hpp"
#include "test_util.hpp"
#include "vlmfig/io/sweep.hpp"
#include "vlmfig/io/writers.hpp"
#include "../support/scratch.hpp"

namespace fs = std::filesystem;

namespace {
using vlmfig_test::Cli;
using vlmfig_test::q;
using vlmfig_test::slurp;
using vlmfig_test::write;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = vlmfig_test::process_scratch() / ("robust_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string cli() { return std::string("'") + VLMFIG_CLI + "'"; }

Cli run(const std::string& args, const fs::path& dir) { return vlmfig_test::run_sh(cli() + " " + args, dir); }

// Runs COMMAND in `dir` (cd first): for relative names and `$$`.
Cli run_in(const fs::path& dir, const std::string& command) {
  return vlmfig_test::run_sh("cd " + q(dir) + " && " + command, dir);
}

// 3 alphas x 2 heights, flat wake: fast.
const char* kSmall = R"(
title = "robustness"
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 4
spanwise = 4
[wake]
model = "flat"
[flight]
alpha_deg = [5.0, 10.0, 15.0]
height_over_span = [0.3, 0.6]
)";

// Another case: the same sweep on a 74 deg delta.
std::string other_case() {
  std::string t = kSmall;
  t.replace(t.find("70.0"), 4, "74.0");
  return t;
}

bool is_regular_file_not_link(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
}  // namespace

// Item 1: a symlink planted under the name the temporary used to have
// (OUT.tmp.PID, OUT.partial.new.PID, DIR/.vlmfig-write-test.PID; $$ is the
// PID that `exec` hands to vlmfig) is never written through.
TEST(CliRobustness, TemporariesNeverFollowPlantedLinks) {
  const fs::path d = fresh_dir("links");
  write(d / "case.toml", kSmall);
  const std::string precious = "precious\n";
  write(d / "victim.txt", precious);
  fs::create_directories(d / "plots");
  const Cli r = run_in(d, "ln -s victim.txt out.json.tmp.$$ && ln -s victim.txt out.json.partial.new.$$ && exec " +
                              cli() + " run case.toml -o out.json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(d / "victim.txt"), precious) << "the output went through a planted link";
  EXPECT_TRUE(is_regular_file_not_link(d / "out.json"));
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "out.json")).at("points").size(), 6u);
  const Cli p = run_in(d, "ln -s ../victim.txt plots/.vlmfig-write-test.$$ && exec " + cli() +
                              " run case.toml --quiet --plot plots -o out2.json");
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(slurp(d / "victim.txt"), precious) << "the plot directory's write test truncated a planted link";
  fs::remove_all(d);
}

// Item 1 and 11: a 255-byte output name (legal) has a temporary too.
TEST(CliRobustness, LongestLegalOutputNameIsWritten) {
  const fs::path d = fresh_dir("longname");
  write(d / "case.toml", kSmall);
  const std::string name = std::string(250, 'x') + ".json";  // 255 bytes: NAME_MAX
  const Cli r = run_in(d, cli() + " run case.toml --quiet -o " + name);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / name));
  // Its journal's name is cut to fit too, and found again by --resume.
  const Cli again = run_in(d, cli() + " run case.toml --quiet --resume -o " + name);
  EXPECT_EQ(again.status, 0) << again.err;
  fs::remove_all(d);
}

// Item 2: a case read from a pipe is fingerprinted from the bytes parsed
// (the same fingerprint as the file), so a journal of another piped case is
// refused.
TEST(CliRobustness, PipedCaseIsFingerprintedFromItsBytes) {
  const fs::path d = fresh_dir("pipe");
  write(d / "a.toml", kSmall);
  write(d / "b.toml", other_case());
  const Cli file = run_in(d, cli() + " run a.toml --quiet");
  const Cli piped = run_in(d, "cat a.toml | " + cli() + " run /dev/stdin --quiet");
  ASSERT_EQ(file.status, 0) << file.err;
  ASSERT_EQ(piped.status, 0) << piped.err;
  const std::string fp = nlohmann::json::parse(file.out).at("case_fingerprint");
  EXPECT_EQ(nlohmann::json::parse(piped.out).at("case_fingerprint"), fp);
  // A's journal (header only, as a run killed before its first point leaves
  // it) does not let B resume into it.
  vlmfig::io::JournalHeader h{fp, std::nullopt, 6};
  write(d / "f.json.partial", vlmfig::io::journal_header_line(h) + "\n");
  const Cli b = run_in(d, "cat b.toml | " + cli() + " run /dev/stdin --quiet --resume -o f.json");
  EXPECT_EQ(b.status, 2) << b.err;
  EXPECT_NE(b.err.find("written for case fingerprint " + fp), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(d / "f.json"));
  fs::remove_all(d);
}

// Item 3: -o naming an input (directly, through a symlink) is refused and
// the input stays as it was: run, namelist, merge.
TEST(CliRobustness, OutputNamingAnInputIsRefused) {
  const fs::path d = fresh_dir("same");
  write(d / "case.toml", kSmall);
  fs::create_symlink("case.toml", d / "link.toml");
  for (const char* cmd : {"run case.toml -o case.toml", "run case.toml -o link.toml",
                                 "run link.toml -o case.toml", "namelist case.toml -o case.toml"}) {
    const Cli r = run_in(d, cli() + " " + std::string(cmd));
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("is the input file"), std::string::npos) << cmd << ": " << r.err;
    EXPECT_EQ(slurp(d / "case.toml"), kSmall) << cmd;
  }
  ASSERT_EQ(run_in(d, cli() + " run case.toml --quiet --shard 1/2 -o s1.json").status, 0);
  ASSERT_EQ(run_in(d, cli() + " run case.toml --quiet --shard 2/2 -o s2.json").status, 0);
  const std::string s1 = slurp(d / "s1.json");
  const Cli m = run_in(d, cli() + " merge s1.json s2.json -o s1.json");
  EXPECT_EQ(m.status, 2) << m.err;
  EXPECT_NE(m.err.find("is the input file s1.json"), std::string::npos) << m.err;
  EXPECT_EQ(slurp(d / "s1.json"), s1);
  fs::remove_all(d);
}

// Item 6: a journal record changed after it was written (a digit of CL),
// or a record whose operating point is not the sweep's at its index (a
// point moved), is refused; so is an edited shard in merge.
TEST(CliRobustness, ChangedJournalAndShardRecordsAreRefused) {
  const fs::path d = fresh_dir("records");
  write(d / "case.toml", kSmall);
  const Cli ref = run_in(d, cli() + " run case.toml --quiet -o ref.json");
  ASSERT_EQ(ref.status, 0) << ref.err;
  const auto j = nlohmann::json::parse(slurp(d / "ref.json"));
  const std::string head =
      vlmfig::io::journal_header_line({j.at("case_fingerprint").get<std::string>(), std::nullopt, 6}) + "\n";
  const vlmfig::PointResult p0 = vlmfig::io::point_from_json(j.at("points").at(0));
  const vlmfig::PointResult p1 = vlmfig::io::point_from_json(j.at("points").at(1));
  const std::string line0 = vlmfig::io::journal_point_line(p0);

  // A good journal resumes to the same bytes (the check passes true records).
  write(d / "r.json.partial", head + line0 + "\n");
  const Cli good = run_in(d, cli() + " run case.toml --quiet --resume -o r.json");
  ASSERT_EQ(good.status, 0) << good.err;
  EXPECT_EQ(slurp(d / "r.json"), slurp(d / "ref.json"));

  // The refusals below leave no output r2.json.
  const std::string partial = "r2.json.partial", resume = cli() + " run case.toml --quiet --resume -o r2.json";
  // One digit of CL changed.
  const std::string cl = vlmfig::io::point_to_json(p0).at("CL").dump();
  std::string edited = line0;
  const auto at = edited.find(cl);
  ASSERT_NE(at, std::string::npos);
  edited[at + 3] = edited[at + 3] == '9' ? '8' : '9';
  write(d / partial, head + edited + "\n");
  const Cli e = run_in(d, resume);
  EXPECT_EQ(e.status, 2) << e.err;
  EXPECT_NE(e.err.find("line 2 is damaged (checksum mismatch"), std::string::npos) << e.err;

  // Point 1's record given index 2 (another operating point of the sweep).
  vlmfig::PointResult moved = p1;
  moved.index = 2;
  write(d / partial, head + vlmfig::io::journal_point_line(moved) + "\n");
  const Cli mv = run_in(d, resume);
  EXPECT_EQ(mv.status, 2) << mv.err;
  EXPECT_NE(mv.err.find("point 2 has "), std::string::npos) << mv.err;
  EXPECT_NE(mv.err.find(", the sweep has "), std::string::npos) << mv.err;
  EXPECT_FALSE(fs::exists(d / "r2.json"));

  // A shard with an edited CL.
  ASSERT_EQ(run_in(d, cli() + " run case.toml --quiet --shard 1/2 -o s1.json").status, 0);
  ASSERT_EQ(run_in(d, cli() + " run case.toml --quiet --shard 2/2 -o s2.json").status, 0);
  auto s1 = nlohmann::json::parse(slurp(d / "s1.json"));
  s1["points"][0]["CL"] = 99.0;
  write(d / "s1.json", s1.dump(2) + "\n");
  const Cli m = run_in(d, cli() + " merge s1.json s2.json -o merged.json");
  EXPECT_EQ(m.status, 2) << m.err;
  EXPECT_NE(m.err.find("s1.json: points_checksum"), std::string::npos) << m.err;
  EXPECT_FALSE(fs::exists(d / "merged.json"));
  fs::remove_all(d);
}

namespace {
// The legacy variant through the port: 10 x 9 panels, relaxed wake, 24
// points, so that a signal finds the port running.
const char* kLegacySweep = R"(
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 10
spanwise = 9
[model]
variant = "legacy"
[flight]
alpha_deg = [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0, 26.0]
height_over_span = [0.5, 1.0]
)";

std::vector<std::string> port_directories(const fs::path& tmpdir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(tmpdir))
    if (e.path().filename().string().rfind("vlmfig-", 0) == 0) v.push_back(e.path().string());
  return v;
}
}  // namespace

// Item 7: SIGINT and SIGTERM sent to vlmfig (not its child) during
// --solver fortran stop it promptly with the interrupt message and the
// signal's status, and leave no temporary directory and no output.
TEST(CliRobustness, FortranSolverObeysSignalsAndCleansUp) {
  const fs::path bin = fs::path(VLMFIG_BIN_DIR) / "vlmfig-legacy";
  if (!fs::exists(bin)) GTEST_SKIP() << "vlmfig-legacy not built";
  for (int sig : {SIGINT, SIGTERM}) {
    const fs::path d = fresh_dir("signal" + std::to_string(sig)), tmp = d / "tmp";
    fs::create_directories(tmp);
    const fs::path c = write(d / "case.toml", kLegacySweep), out = d / "out.json", err = d / "err.txt";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::setenv("TMPDIR", tmp.c_str(), 1);
      // As from an interactive shell: a test run in the background (where a
      // shell ignores SIGINT for its jobs) must not pass that on.
      ::signal(SIGINT, SIG_DFL);
      ::signal(SIGTERM, SIG_DFL);
      const int null = ::open("/dev/null", O_WRONLY);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(null, 1);
      ::dup2(e, 2);
      ::execl(VLMFIG_CLI, VLMFIG_CLI, "run", c.c_str(), "--solver", "fortran", "-o", out.c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Wait until the port's directory exists (the port is running), then
    // give it 0.2 s more so that a child is started.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (port_directories(tmp).empty() && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto sent = std::chrono::steady_clock::now();
    ::kill(pid, sig);
    int st = 0;
    ::waitpid(pid, &st, 0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    EXPECT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == sig) << "status " << st << ": " << slurp(err);
    // One point of the port takes well under a second here; 5 s means the
    // signal waited for the sweep.
    EXPECT_LT(seconds, 5.0);
    EXPECT_NE(slurp(err).find(sig == SIGINT ? "vlmfig: interrupted (SIGINT)" : "vlmfig: interrupted (SIGTERM)"),
              std::string::npos)
        << slurp(err);
    EXPECT_EQ(port_directories(tmp), std::vector<std::string>{}) << "the port's temporary directory was left";
    EXPECT_FALSE(fs::exists(out));
    fs::remove_all(d);
  }
}

// Item 5: at 400 panels the bytes do not depend on --threads, on
// OPENBLAS_NUM_THREADS, nor on the run (repeated 2-thread runs).
TEST(CliRobustness, BytesDoNotDependOnAnyThreadSetting) {
  const fs::path d = fresh_dir("threads400");
  const fs::path c = write(d / "case.toml", R"(
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 20
spanwise = 20
[wake]
model = "flat"
[flight]
alpha_deg = [10.0, 20.0]
height_over_span = [0.4, 1.0]
)");
  const Cli base = run("run " + q(c) + " --threads 1 --quiet", d);
  ASSERT_EQ(base.status, 0) << base.err;
  for (const char* env : {"OPENBLAS_NUM_THREADS=1", "OPENBLAS_NUM_THREADS=2", "OPENBLAS_NUM_THREADS=2",
                                 "OPENBLAS_NUM_THREADS=2", ""})
    for (const char* threads : {"1", "2"}) {
      const Cli r = vlmfig_test::run_sh(std::string(env) + " " + cli() + " run " + q(c) + " --quiet --threads " + threads, d);
      ASSERT_EQ(r.status, 0) << r.err;
      EXPECT_EQ(r.out, base.out) << env << " --threads " << threads;
    }
  fs::remove_all(d);
}

// Item 8: what would allocate without bound is refused before it is
// allocated, naming the key and the estimate: an endless piped case, a
// lattice beyond the process's address-space limit (not only the
// machine's memory), a shard claiming 1e12 points. `ulimit -v` bounds a
// regression to 4 GB instead of the machine; `timeout` bounds a hang.
TEST(CliRobustness, UnboundedInputsAreRefusedBeforeAllocating) {
  const fs::path d = fresh_dir("unbounded");
  // AddressSanitizer reserves terabytes of shadow address space at start-up,
  // so an ASan-built CLI cannot start under `ulimit -v`: the two
  // address-space cases run in the ordinary build only.
#if defined(__SANITIZE_ADDRESS__)
  constexpr bool kAddressLimitUsable = false;
#else
  constexpr bool kAddressLimitUsable = true;
#endif
  if (kAddressLimitUsable) {
    const Cli pipe = run_in(d, "ulimit -v 4000000; yes '# endless' | timeout 60 " + cli() + " run /dev/stdin");
    EXPECT_EQ(pipe.status, 2) << pipe.err;
    EXPECT_NE(pipe.err.find("over the limit of 1048576 bytes"), std::string::npos) << pipe.err;

    // 100 x 100 panels: 3 N^2 doubles = 2.4 GB, over 80 % of a 2 GB address space.
    write(d / "big.toml", "[lattice]\nchordwise = 100\nspanwise = 100\n[wake]\nmodel = \"flat\"\n");
    const Cli big = run_in(d, "ulimit -v 2000000; timeout 60 " + cli() + " run big.toml");
    EXPECT_EQ(big.status, 2) << big.err;
    EXPECT_NE(big.err.find("lattice.chordwise = 100"), std::string::npos) << big.err;
    EXPECT_NE(big.err.find("the address-space limit (ulimit -v)"), std::string::npos) << big.err;
  }

  write(d / "case.toml", kSmall);
  ASSERT_EQ(run_in(d, cli() + " run case.toml --quiet --shard 1/2 -o s1.json").status, 0);
  ASSERT_EQ(run_in(d, cli() + " run case.toml --quiet --shard 2/2 -o s2.json").status, 0);
  for (const char* f : {"s1.json", "s2.json"}) {
    auto s = nlohmann::json::parse(slurp(d / f));
    s["shard"]["total_points"] = 1000000000000ULL;
    write(d / f, s.dump(2) + "\n");
  }
  // Under ASan only the time bound (see above).
  const Cli m = run_in(d, std::string(kAddressLimitUsable ? "ulimit -v 4000000; " : "") + "timeout 60 " + cli() +
                              " merge s1.json s2.json");
  EXPECT_EQ(m.status, 2) << m.err;
  EXPECT_NE(m.err.find("999999999994 of 1000000000000 points missing (indices 6 7 8"), std::string::npos) << m.err;
  fs::remove_all(d);
}

// Item 11: the smaller ones. A UTF-8 byte-order mark is not part of the
// text; --point -1 is refused, not wrapped; a journal without a point does
// not block the next run; a journal locked by a running vlmfig is refused;
// `..` in -o is resolved by the kernel (through a symlinked directory).
TEST(CliRobustness, SmallerInputAndOutputCases) {
  const fs::path d = fresh_dir("smaller");
  write(d / "case.toml", kSmall);
  write(d / "bom.toml", "\xEF\xBB\xBF" + std::string(kSmall));
  const Cli bom = run_in(d, cli() + " run bom.toml --quiet");
  ASSERT_EQ(bom.status, 0) << bom.err;
  EXPECT_EQ(nlohmann::json::parse(bom.out).at("points").size(), 6u);

  const Cli point = run_in(d, cli() + " namelist case.toml --point -1");
  EXPECT_EQ(point.status, 2) << point.err;
  EXPECT_NE(point.err.find("--point -1 out of range: must be within 0..5"), std::string::npos) << point.err;

  const std::string fp = nlohmann::json::parse(run_in(d, cli() + " run case.toml --quiet").out).at("case_fingerprint");
  write(d / "h.json.partial", vlmfig::io::journal_header_line({fp, std::nullopt, 6}) + "\n");
  const Cli header_only = run_in(d, cli() + " run case.toml --quiet -o h.json");
  EXPECT_EQ(header_only.status, 0) << header_only.err;
  EXPECT_TRUE(fs::exists(d / "h.json"));
  EXPECT_FALSE(fs::exists(d / "h.json.partial"));

  write(d / "l.json.partial", vlmfig::io::journal_header_line({fp, std::nullopt, 6}) + "\n");
  const int fd = ::open((d / "l.json.partial").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as a running vlmfig holds it
  const Cli locked = run_in(d, cli() + " run case.toml --quiet --resume -o l.json");
  ::close(fd);
  EXPECT_EQ(locked.status, 2) << locked.err;
  EXPECT_NE(locked.err.find("is being written by another vlmfig run"), std::string::npos) << locked.err;
  EXPECT_FALSE(fs::exists(d / "l.json"));

  fs::create_directories(d / "real" / "sub");
  fs::create_directory_symlink("real/sub", d / "link");
  const Cli dots = run_in(d, cli() + " run case.toml --quiet -o link/../dots.json");
  EXPECT_EQ(dots.status, 0) << dots.err;
  EXPECT_TRUE(fs::exists(d / "real" / "dots.json")) << "the kernel's link/.. is real/";
  EXPECT_FALSE(fs::exists(d / "dots.json"));
  fs::remove_all(d);
}
