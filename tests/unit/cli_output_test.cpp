// Where -o writes (modern/app/output.hpp) and what SIGINT/SIGTERM leave
// (modern/app/interrupt.hpp), through the real CLI.
//
// Safety: no test writes to a device or a system path directly. Special
// targets are reached only through FIFOs and symlinks made in the test's
// scratch directory under the build tree, so a regression (the output
// replaced by a regular file) replaces the test's own symlink, never
// /dev/full or /dev/stdout. Interrupts go to a child this test started,
// which is waited for with a bound.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../support/scratch.hpp"
#include "cli_process.hpp"
#include "test_util.hpp"

namespace fs = std::filesystem;

namespace {
using vlmfig_test::Cli;
using vlmfig_test::q;
using vlmfig_test::slurp;
using vlmfig_test::write;

// `sh -c SCRIPT` with stdout captured; stderr to dir/stderr.txt.
Cli shell(const std::string& script, const fs::path& dir) { return vlmfig_test::run_sh("( " + script + " )", dir); }
std::string cli() { return q(VLMFIG_CLI); }

const char* kCase = R"(
title = "output target test"
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 4
spanwise = 4
[wake]
model = "flat"
[flight]
alpha_deg = [5.0, 10.0]
height_over_span = 0.5
)";

std::vector<std::string> names_in(const fs::path& d) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(d)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}
bool is_result(const std::string& text) {
  try {
    return nlohmann::json::parse(text).at("schema") == "vlmfig-result/1";
  } catch (...) {
    return false;
  }
}
}  // namespace

TEST(CliOutput, SymlinkToAFileIsWrittenThroughAndStaysALink) {
  const fs::path d = vlmfig_test::scratch_dir("out_symlink");
  const fs::path c = write(d / "case.toml", kCase);
  fs::create_directories(d / "data");
  write(d / "data" / "target.json", "old contents\n");
  fs::permissions(d / "data" / "target.json", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::create_symlink("data/target.json", d / "link.json");  // relative, resolved from the link's folder
  const Cli r = shell("cd " + q(d) + " && " + cli() + " run case.toml -o link.json", d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(d / "link.json")) << "the symlink was replaced by a file";
  EXPECT_TRUE(is_result(slurp(d / "data" / "target.json"))) << "the link's target was left stale";
  EXPECT_EQ(fs::status(d / "data" / "target.json").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  // The temporary sat beside the target and is gone; no journal is left.
  EXPECT_EQ(names_in(d / "data"), std::vector<std::string>{"target.json"});
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"case.toml", "data", "link.json"}));
  (void)c;
}

TEST(CliOutput, FifoIsWrittenIntoNotReplaced) {
  const fs::path d = vlmfig_test::scratch_dir("out_fifo");
  const fs::path c = write(d / "case.toml", kCase);
  const fs::path fifo = d / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // The reader is bounded by timeout(1): a run that never opens the FIFO
  // fails the test instead of hanging it.
  const Cli r = shell("timeout 120 cat " + q(fifo) + " > " + q(d / "got.json") + " & " + cli() + " run " + q(c) +
                          " -o " + q(fifo) + "; rc=$?; wait; exit $rc",
                      d);
  ASSERT_EQ(r.status, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced";
  EXPECT_TRUE(is_result(slurp(d / "got.json"))) << "the reader got: " << slurp(d / "got.json");
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"case.toml", "got.json", "pipe"})) << "no journal, no temporary";
}

TEST(CliOutput, DescriptorLinksAreWrittenIntoTheDescriptor) {
  const fs::path d = vlmfig_test::scratch_dir("out_fd");
  const fs::path c = write(d / "case.toml", kCase);
  // A symlink to /proc/self/fd/1 is what /dev/stdout is; the test uses its
  // own link so a regression replaces only that link.
  fs::create_symlink("/proc/self/fd/1", d / "stdout_link");
  const Cli a = shell(cli() + " run " + q(c) + " -o " + q(d / "stdout_link"), d);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_TRUE(is_result(a.out)) << a.out;
  EXPECT_TRUE(fs::is_symlink(d / "stdout_link"));
  // /dev/fd/3 opened by the shell onto a file: written through the descriptor.
  const Cli b = shell(cli() + " run " + q(c) + " --format csv -o /dev/fd/3 3>" + q(d / "fd3.csv"), d);
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(slurp(d / "fd3.csv").rfind("alpha_deg,", 0), 0u) << slurp(d / "fd3.csv");
  // A descriptor not open for writing is refused up front, exit 2.
  const Cli e = shell(cli() + " run " + q(c) + " -o /dev/fd/3 3<" + q(c), d);
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("open read-only"), std::string::npos) << e.err;
  // --resume needs a regular file for its journal.
  const Cli f = shell(cli() + " run " + q(c) + " --resume -o " + q(d / "stdout_link"), d);
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("--resume needs -o FILE naming a regular file"), std::string::npos) << f.err;
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"case.toml", "fd3.csv", "stdout_link"}));
}

TEST(CliOutput, FullDeviceIsAnErrorAndTheLinkStays) {
  struct stat full {};
  if (::stat("/dev/full", &full) != 0 || !S_ISCHR(full.st_mode)) GTEST_SKIP() << "no /dev/full here";
  const fs::path d = vlmfig_test::scratch_dir("out_full");
  const fs::path c = write(d / "case.toml", kCase);
  fs::create_symlink("/dev/full", d / "full_link");  // a regression replaces this link, not the device
  const Cli r = shell(cli() + " run " + q(c) + " -o " + q(d / "full_link"), d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_symlink(d / "full_link"));
  EXPECT_EQ(fs::read_symlink(d / "full_link"), fs::path("/dev/full"));
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"case.toml", "full_link"}));
  // stdout redirected to a full device: the same error, not a silent rc 0.
  const Cli s = shell(cli() + " run " + q(c) + " >" + q(d / "full_link"), d);
  EXPECT_EQ(s.status, 2) << s.err;
  EXPECT_NE(s.err.find("No space left on device"), std::string::npos) << s.err;
}

// Runs `vlmfig ARGS` in a child with RLIMIT_FSIZE = limit bytes and SIGXFSZ
// ignored, so a write beyond the limit fails with EFBIG, as a write to a
// full disk fails with ENOSPC. Returns the exit code; stderr in *err.
int run_with_file_size_limit(const std::vector<std::string>& args, rlim_t limit, const fs::path& dir,
                             std::string* err) {
  const fs::path e = dir / "stderr.txt";
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int fd = ::open(e.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::signal(SIGXFSZ, SIG_IGN);
    const struct rlimit rl{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &rl);
    std::vector<char*> argv{const_cast<char*>(VLMFIG_CLI)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(VLMFIG_CLI, argv.data());
    ::_exit(127);
  }
  int st = 0;
  ::waitpid(pid, &st, 0);
  *err = slurp(e);
  fs::remove(e);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

// The limit sits between the journal and the output: the final write fails, the error names the journal
// and the --resume command, no temporary is left, and that command then
// finishes the run with the bytes of an uninterrupted one.
TEST(CliOutput, FailedWriteKeepsOnlyTheJournalAndSaysHowToResume) {
  const fs::path d = vlmfig_test::scratch_dir("out_efbig");
  const fs::path c = write(d / "case.toml", kCase);
  const Cli ref = shell(cli() + " run " + q(c) + " -o " + q(d / "ref.json"), d);
  ASSERT_EQ(ref.status, 0) << ref.err;
  const std::string expected = slurp(d / "ref.json");
  fs::remove(d / "ref.json");
  const fs::path out = d / "r.json", journal = d / "r.json.partial";
  // One byte short of the output: only its final write can fail (the
  // journal, one compact line a point, is smaller; asserted below).
  const rlim_t limit = static_cast<rlim_t>(expected.size() - 1);
  std::string err;
  const int rc = run_with_file_size_limit({"run", c.string(), "-o", out.string()}, limit, d, &err);
  ASSERT_TRUE(fs::exists(journal)) << err;
  const std::string kept = slurp(journal);
  ASSERT_EQ(std::count(kept.begin(), kept.end(), '\n'), 3)
      << "the journal (" << fs::file_size(journal) << " bytes) must fit under the limit (" << limit
      << " bytes) for this test to mean anything: " << err;
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find("writing the output " + out.string() + " failed (File too large)"), std::string::npos) << err;
  EXPECT_NE(err.find("the 2 computed points are kept in " + journal.string()), std::string::npos) << err;
  EXPECT_NE(err.find(" -o " + out.string() + " --resume"), std::string::npos) << err;
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"case.toml", "r.json.partial"}));
  const Cli res = shell(cli() + " run " + q(c) + " -o " + q(out) + " --resume", d);
  ASSERT_EQ(res.status, 0) << res.err;
  EXPECT_EQ(slurp(out), expected);
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"case.toml", "r.json"}));
}

namespace {
// 2 heights x 20 alphas, 10 x 8 relaxed: tens of ms a point, so a signal
// after the second point lands well before the end.
const char* kSlow = R"(
title = "interrupt test"
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 10
spanwise = 8
[flight]
alpha_deg = [4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 21.0, 22.0, 23.0]
height_over_span = [0.5, 1.0]
)";

std::size_t lines_in(const fs::path& p) {
  const std::string s = slurp(p);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

struct Child {
  int status = -1;  // waitpid status
  bool finished_in_time = false;
  std::string err;
};

// Starts `vlmfig ARGS` (stderr to dir/stderr.txt, stdout to dir/stdout.txt),
// waits until `ready()` (at most 60 s), sends `sig`, waits for the exit (at
// most 60 s, then SIGKILL).
template <class Ready>
Child interrupt(const std::vector<std::string>& args, const fs::path& dir, int sig, Ready ready) {
  const fs::path err = dir / "stderr.txt", out = dir / "stdout.txt";
  const pid_t pid = fork();
  if (pid < 0) return {};
  if (pid == 0) {
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv{const_cast<char*>(VLMFIG_CLI)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(VLMFIG_CLI, argv.data());
    ::_exit(127);
  }
  auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!ready() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, sig);
  Child c;
  until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < until) {
    if (::waitpid(pid, &c.status, WNOHANG) == pid) {
      c.finished_in_time = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!c.finished_in_time) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &c.status, 0);
  }
  c.err = slurp(err);
  fs::remove(err);
  fs::remove(out);
  return c;
}
}  // namespace

TEST(CliInterrupt, SigintSaysWhatIsJournalledAndHowToResume) {
  const fs::path d = vlmfig_test::scratch_dir("interrupt_int");
  const fs::path c = write(d / "case.toml", kSlow);
  const fs::path out = d / "r.json", journal = d / "r.json.partial";
  const Child k = interrupt({"run", c.string(), "--quiet", "-o", out.string()}, d, SIGINT,
                            [&] { return fs::exists(journal) && lines_in(journal) >= 3; });
  ASSERT_TRUE(k.finished_in_time) << "the interrupted run did not exit within 60 s";
  ASSERT_TRUE(WIFSIGNALED(k.status)) << "the run finished before the signal; make kSlow slower. stderr: " << k.err;
  EXPECT_EQ(WTERMSIG(k.status), SIGINT) << "the shell must see 130";
  // The note counts the points the journal holds when the signal arrived
  // (a point finishing during the handler may add one line after it).
  const std::size_t kept = lines_in(journal) - 1;
  EXPECT_GE(kept, 2u);
  EXPECT_LT(kept, 40u);
  const std::string note = "of 40 points are journalled in " + journal.string() + "; continue with:";
  ASSERT_NE(k.err.find("vlmfig: interrupted (SIGINT); "), std::string::npos) << k.err;
  EXPECT_NE(k.err.find(note), std::string::npos) << k.err;
  const std::string resume = std::string(VLMFIG_CLI) + " run " + c.string() + " --quiet -o " + out.string() + " --resume";
  EXPECT_NE(k.err.find("\n  " + resume + "\n"), std::string::npos) << k.err;
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"case.toml", "r.json.partial"})) << "no output temporary left";
  // The printed command finishes the run.
  const Cli r = shell(resume, d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(out)).at("points").size(), 40u);
  EXPECT_EQ(names_in(d), (std::vector<std::string>{"case.toml", "r.json"}));
}

TEST(CliInterrupt, SigtermWithoutJournalSaysNothingIsKept) {
  const fs::path d = vlmfig_test::scratch_dir("interrupt_term");
  const fs::path c = write(d / "case.toml", kSlow);
  // Signalled once the first progress line shows the sweep is under way.
  const fs::path err = d / "stderr.txt";
  const Child k = interrupt({"run", c.string(), "--progress"}, d, SIGTERM,
                            [&] { return fs::exists(err) && fs::file_size(err) > 0; });
  ASSERT_TRUE(k.finished_in_time);
  ASSERT_TRUE(WIFSIGNALED(k.status)) << "the run finished before the signal; make kSlow slower";
  EXPECT_EQ(WTERMSIG(k.status), SIGTERM) << "the shell must see 143";
  EXPECT_NE(k.err.find("vlmfig: interrupted (SIGTERM); no journal without -o FILE"), std::string::npos) << k.err;
  EXPECT_EQ(names_in(d), std::vector<std::string>{"case.toml"});
}

// ---- ordinary use: the case as a new user writes it

TEST(CliCase, FreeAirInAHeightSweepIsTheFreeAirPoint) {
  const fs::path d = vlmfig_test::scratch_dir("case_free");
  const std::string base = "title = \"free air in a sweep\"\n[planform]\nleading_edge_sweep_deg = 70.0\n"
                           "[lattice]\nchordwise = 4\nspanwise = 4\n[wake]\nmodel = \"flat\"\n"
                           "[flight]\nalpha_deg = 10.0\n";
  const fs::path sweep = write(d / "sweep.toml", base + "height_over_span = [0.2, \"free\"]\n");
  const fs::path free = write(d / "free.toml", base);
  const Cli a = shell(cli() + " run " + q(sweep), d), b = shell(cli() + " run " + q(free), d);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  ASSERT_EQ(ja.at("points").size(), 2u);
  EXPECT_EQ(ja.at("title"), "free air in a sweep");
  EXPECT_EQ(ja["points"][0]["height_over_span"], 0.2);
  EXPECT_TRUE(ja["points"][1]["height_over_span"].is_null()) << "free air is null in the JSON, as trim writes it";
  // The same computation as a free-air case: equal to the last bit.
  EXPECT_EQ(ja["points"][1]["CL"].get<double>(), jb["points"][0]["CL"].get<double>());
  EXPECT_EQ(ja["points"][1]["CM"].get<double>(), jb["points"][0]["CM"].get<double>());
  EXPECT_GT(ja["points"][0]["CL"].get<double>(), ja["points"][1]["CL"].get<double>()) << "ground effect adds lift";
  // CSV: shortest round-trip numbers, free air an empty cell.
  const Cli csv = shell(cli() + " run " + q(sweep) + " --format csv", d);
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_NE(csv.out.find("\n10,0.2,"), std::string::npos) << csv.out;
  EXPECT_NE(csv.out.find("\n10,,"), std::string::npos) << csv.out;
  EXPECT_EQ(csv.out.find("0.20000000000000001"), std::string::npos) << csv.out;
}

TEST(CliCase, CsvCarriesTheDerivativesExactly) {
  const fs::path d = vlmfig_test::scratch_dir("case_csv_deriv");
  const std::string ex = std::string(VLMFIG_EXAMPLES_DIR) + "/flap_derivatives.toml";
  const Cli j = shell(cli() + " run " + q(ex), d), c = shell(cli() + " run " + q(ex) + " --format csv", d);
  ASSERT_EQ(j.status, 0) << j.err;
  ASSERT_EQ(c.status, 0) << c.err;
  std::istringstream in(c.out);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> cols;
  {
    std::stringstream hs(header);
    for (std::string f; std::getline(hs, f, ',');) cols.push_back(f);
  }
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  ASSERT_LT(col("dCL_dalpha_per_deg"), cols.size()) << header;
  ASSERT_LT(col("dCM_ddelta0_per_deg"), cols.size()) << header;
  const auto doc = nlohmann::json::parse(j.out);
  std::size_t row = 0;
  for (std::string line; std::getline(in, line); ++row) {
    std::vector<std::string> v;
    std::stringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) v.push_back(f);
    ASSERT_EQ(v.size(), cols.size()) << line;
    const auto& der = doc["points"][row]["derivatives"];
    // Shortest round-trip text reads back to the same double as the JSON's.
    EXPECT_EQ(std::stod(v[col("dCL_dalpha_per_deg")]), der["dCL_dalpha_per_deg"].get<double>());
    EXPECT_EQ(std::stod(v[col("dCL_ddelta0_per_deg")]), der["dCL_ddelta_per_deg"][0].get<double>());
    EXPECT_EQ(std::stod(v[col("dCM_ddelta0_per_deg")]), der["dCM_ddelta_per_deg"][0].get<double>());
    EXPECT_EQ(std::stod(v[col("CL")]), doc["points"][row]["CL"].get<double>());
  }
  EXPECT_EQ(row, doc["points"].size());
}

TEST(CliCase, AnglesThatAllLookLikeRadiansDrawAWarning) {
  const fs::path d = vlmfig_test::scratch_dir("case_radians");
  const std::string base = "[planform]\nleading_edge_sweep_deg = 70.0\n[lattice]\nchordwise = 4\nspanwise = 4\n"
                           "[wake]\nmodel = \"flat\"\n";
  const std::string flap = "[[flaps]]\nedge = \"trailing\"\nhinge = [[0.85, 0.05], [0.85, 0.28]]\n";
  const fs::path rad =
      write(d / "rad.toml", base + "[flight]\nalpha_deg = [0.1, 0.2, 0.3, 0.4]\n" + flap + "deflection_deg = 0.2\n");
  const fs::path deg =
      write(d / "deg.toml", base + "[flight]\nalpha_deg = [0.1, 0.2, 10.0]\n" + flap + "deflection_deg = 0.2\n");
  const Cli r = shell(cli() + " run " + q(rad), d), g = shell(cli() + " run " + q(deg), d);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_NE(r.err.find("warning: every angle of the case is below 1 deg (flight.alpha_deg = [0.1, 0.2, 0.3, 0.4], "
                       "flaps[0].deflection_deg = [0.2]): angles are in degrees; were they given in radians?"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(g.err.find("radians"), std::string::npos) << "one angle of 10 deg: degrees. " << g.err;
}

TEST(CliCase, ADirectoryAsTheCaseIsNamed) {
  const fs::path d = vlmfig_test::scratch_dir("case_dir");
  const Cli r = shell(cli() + " run " + q(d), d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(d.string() + " is a directory, not a case file"), std::string::npos) << r.err;
}

TEST(CliCase, LegacyWakeWarningSaysItIsThe1990Iteration) {
  const fs::path d = vlmfig_test::scratch_dir("case_legacy_warn");
  const std::string ex = std::string(VLMFIG_EXAMPLES_DIR) + "/listed_1990.toml";
  const Cli r = shell(cli() + " run " + q(ex) + " --variant legacy", d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("relaxed wake not converged"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("this is the 1990 wake iteration's behaviour"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("QUIRKS.md Q3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the reference variant traces the wake"), std::string::npos) << r.err;
}
