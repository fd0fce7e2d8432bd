// io/fortran_runner.cpp - `--solver fortran` plumbing.
#include "vlmfig/io/fortran_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"

namespace vlmfig::io {

std::map<std::string, std::string> parse_legacy_result(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    auto trim = [](std::string s) {
      const auto b = s.find_first_not_of(" \t\r");
      const auto e = s.find_last_not_of(" \t\r");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    };
    out[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
  }
  return out;
}

std::filesystem::path locate_legacy_executable(const std::filesystem::path& self) {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::weakly_canonical(self, ec).parent_path();
  if (ec || dir.empty()) dir = self.parent_path();
  return dir / "vlmfig-legacy";
}

namespace {
double number(const std::map<std::string, std::string>& kv, const std::string& key) {
  const auto it = kv.find(key);
  if (it == kv.end()) throw std::runtime_error("vlmfig-legacy result has no '" + key + "'");
  std::string v = it->second;
  for (char& ch : v)
    if (ch == 'D' || ch == 'd') ch = 'E';
  try {
    return std::stod(v);
  } catch (const std::exception&) {
    throw std::runtime_error("vlmfig-legacy result: '" + key + "' is not a number: " + it->second);
  }
}

// The child being waited for and the first SIGINT/SIGTERM seen meanwhile.
// The handler only forwards the signal (kill is async-signal-safe); the
// waiting thread cleans up and re-raises it.
std::atomic<pid_t> g_child{0};
std::atomic<int> g_signal{0};

void forward_signal(int sig) {
  int none = 0;
  (void)g_signal.compare_exchange_strong(none, sig);
  const pid_t child = g_child.load();
  if (child > 0) ::kill(child, sig);
}

// SIGINT and SIGTERM forwarded to the child while the port runs (a signal
// the caller ignores, e.g. under nohup, stays ignored); the old handlers
// are restored by the destructor.
class SignalForwarding {
 public:
  SignalForwarding() {
    g_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = forward_signal;
    sigemptyset(&sa.sa_mask);
    for (int k = 0; k < 2; ++k) {
      const int sig = k == 0 ? SIGINT : SIGTERM;
      installed_[k] = ::sigaction(sig, nullptr, &old_[k]) == 0 && old_[k].sa_handler != SIG_IGN &&
                      ::sigaction(sig, &sa, nullptr) == 0;
    }
  }
  SignalForwarding(const SignalForwarding&) = delete;
  SignalForwarding& operator=(const SignalForwarding&) = delete;
  ~SignalForwarding() { restore(); }
  void restore() noexcept {
    for (int k = 0; k < 2; ++k)
      if (installed_[k]) ::sigaction(k == 0 ? SIGINT : SIGTERM, &old_[k], nullptr);
    installed_[0] = installed_[1] = false;
  }

 private:
  struct sigaction old_[2] {};
  bool installed_[2] = {false, false};
};

// Runs `exe nml res` in `dir` (fork and exec, no shell), stdout to
// /dev/null and stderr to `err`; the wait status, or -1 when it could not
// be started.
int run_child(const std::filesystem::path& exe, const std::filesystem::path& nml, const std::filesystem::path& res,
              const std::filesystem::path& dir, const std::filesystem::path& err) {
  const std::string e = exe.string(), n = nml.string(), r = res.string(), d = dir.string(), ef = err.string();
  char* argv[] = {const_cast<char*>(e.c_str()), const_cast<char*>(n.c_str()), const_cast<char*>(r.c_str()), nullptr};
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {  // the child: async-signal-safe calls only, until exec
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    for (int sig : {SIGINT, SIGTERM}) {
      struct sigaction cur {};
      if (::sigaction(sig, nullptr, &cur) == 0 && cur.sa_handler != SIG_IGN) ::sigaction(sig, &dfl, nullptr);
    }
    const int out = ::open("/dev/null", O_WRONLY);
    const int errfd = ::open(ef.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0600);
    if (out < 0 || errfd < 0 || ::chdir(d.c_str()) != 0 || ::dup2(out, 1) < 0 || ::dup2(errfd, 2) < 0) ::_exit(127);
    ::execv(e.c_str(), argv);
    ::_exit(127);
  }
  g_child.store(pid);
  if (const int sig = g_signal.load()) ::kill(pid, sig);  // arrived between fork and the store
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  g_child.store(0);
  return status;
}

std::string describe_status(int status) {
  if (status == -1) return "could not be started";
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "wait status " + std::to_string(status);
}
}  // namespace

void check_fortran_case(const Case& c) {
  for (const auto& issues : {validate(c), fortran_port_issues(c)})
    if (!issues.empty()) throw CaseError(issues.front());
  // The ground clearance (every lattice point of the flapped wing above the
  // ground at each alpha) is the modern solver's check: its InputError names
  // the height, the alpha and the minimum h/b. One flat-wake solve per point
  // in ground effect (at most 10 x 9 panels here), discarded.
  Case flat = c;
  flat.wake.model = WakeModel::flat;
  for (const OperatingPoint& op : operating_points(c)) {
    if (!op.height_over_span) continue;
    try {
      (void)solve_point(flat, op);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception&) {
      // Anything else is for the port to meet (and report) itself.
    }
  }
}

Result run_fortran(const Case& c, const std::filesystem::path& exe) {
  check_fortran_case(c);
  if (!std::filesystem::exists(exe))
    throw std::runtime_error("--solver fortran: " + exe.string() +
                             " not found (build the legacy_fortran targets; it must sit next to vlmfig)");
  Result r;
  r.variant = c.model.variant;
  r.solver = "fortran";
  const double cr = c.planform.root_chord;
  r.reference_chord = c.reference.chord.value_or(cr);
  r.moment_x = c.reference.moment_x;
  std::random_device rd;
  std::filesystem::path tmp;
  for (int attempt = 0;; ++attempt) {  // a new directory of our own (mode 0700), never an existing one
    tmp = std::filesystem::temp_directory_path() / ("vlmfig-" + std::to_string(rd()) + std::to_string(rd()));
    if (::mkdir(tmp.c_str(), 0700) == 0) break;
    if (errno != EEXIST || attempt > 100)
      throw std::runtime_error("--solver fortran: cannot create a directory in " +
                               std::filesystem::temp_directory_path().string() + " (" + std::strerror(errno) + ")");
  }
  SignalForwarding forwarding;
  try {
    for (const OperatingPoint& op : operating_points(c)) {
      const auto nml = tmp / "case.nml";
      const auto res = tmp / "result.txt";
      const auto err = tmp / "stderr.txt";
      std::filesystem::remove(res);
      {
        std::string text;
        try {
          text = write_namelist(c, op);
        } catch (const std::invalid_argument& e) {
          throw CaseError("", e.what());  // a case the 1990 program cannot take: bad input (exit 2)
        }
        std::ofstream out(nml);
        out << text;
      }
      const int status = run_child(exe, nml, res, tmp, err);
      if (const int sig = g_signal.load()) {
        // Interrupted: no temporary directory left, then the signal's own
        // action (the CLI prints what was kept and exits 128 + signal).
        std::error_code ec;
        std::filesystem::remove_all(tmp, ec);
        forwarding.restore();
        ::raise(sig);
        throw std::runtime_error(std::string("interrupted (") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + ")");
      }
      std::ifstream rin(res);
      if (status != 0 || !rin) {
        std::ifstream ein(err);
        std::stringstream es;
        es << ein.rdbuf();
        throw std::runtime_error("vlmfig-legacy failed (" + describe_status(status) + "): " + es.str());
      }
      std::stringstream ss;
      ss << rin.rdbuf();
      const auto kv = parse_legacy_result(ss.str());
      if (kv.count("schema") == 0 || kv.at("schema") != "vlmfig-legacy-result/1")
        throw std::runtime_error("vlmfig-legacy result: unknown schema (expected vlmfig-legacy-result/1)");
      PointResult p;
      p.point = op;
      p.loads.CL_potential = number(kv, "CL_potential");
      p.loads.CL_vortex = number(kv, "CL_vortex");
      p.loads.CL = number(kv, "CL");
      p.loads.CM_potential = number(kv, "CM_potential");
      p.loads.CM_vortex = number(kv, "CM_vortex");
      p.loads.CM = number(kv, "CM");
      p.loads.Kp = number(kv, "Kp");
      p.loads.Kv = number(kv, "Kv");
      p.wake.model = c.wake.model;
      p.wake.iterations = static_cast<int>(number(kv, "iterations"));
      p.wake.converged = kv.count("converged") && kv.at("converged") == "yes";
      p.wake.residual_deg = number(kv, "residual_deg");
      r.geometry.span = number(kv, "span") * cr;
      r.geometry.area = number(kv, "area") * cr * cr;
      r.geometry.aspect_ratio = number(kv, "aspect_ratio");
      r.geometry.mean_chord = r.geometry.area / r.geometry.span;
      r.points.push_back(p);
    }
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove_all(tmp, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::remove_all(tmp, ec);
  r.reference_area = r.geometry.area;
  return r;
}

}  // namespace vlmfig::io
