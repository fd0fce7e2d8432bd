// vlmfig run CASE.toml [--format json|csv|table] [-o FILE]
//                      [--variant legacy|reference] [--solver modern|fortran]
//                      [--threads N] [--shard K/N] [--resume] [--strict]
//                      [--progress] [--quiet]
//
// With -o FILE each completed point is appended to the journal FILE.partial
// (docs/sweeps.md); --resume continues from it; the final FILE is written
// atomically and the journal removed. Exit codes: commands.hpp.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "case_command.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/fortran_runner.hpp"
#include "vlmfig/io/namelist.hpp"
#include "vlmfig/lifting_line.hpp"
#include "vlmfig/io/sweep.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"
#include "vlmfig/io/vtk.hpp"                // views (VIEW)
#include "vlmfig/io/files.hpp"               // views (VIEW)
#include "vlmfig/plot/sweep_plots.hpp"      // views (VIEW)
#include "vlmfig/report/report.hpp"         // views (VIEW)
#include "vlmfig/parallel.hpp"
#include "vlmfig_version.hpp"

namespace vlmfig::cli {
namespace {

// Errors of a case-reading subcommand, mapped to exit codes.
int guarded(const std::string& case_file, const std::function<int()>& body) {
  try {
    return body();
  } catch (const vlmfig::InputError& e) {
    std::cerr << "vlmfig: " << case_file << ": " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "vlmfig: " << e.what() << "\n";
    return 2;
  } catch (const vlmfig::io::CaseError& e) {
    std::cerr << "vlmfig: " << case_file << ": " << e.what() << "\n";
    return 2;
  } catch (const vlmfig::io::SweepError& e) {
    std::cerr << "vlmfig: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vlmfig: " << e.what() << "\n";
    return 1;
  }
}

struct RunOptions {
  std::string case_file, format = "json", output, variant, solver = "modern", shard, method;
  int threads = 0;
  bool resume = false, strict = false, progress = false, quiet = false;
};

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A killed run leaves its unfinished temporaries (the output's
// FILE.tmp.PID.RANDOM, the journal's FILE.partial.new.PID.RANDOM: io/files.hpp
// create_temporary); on resume, delete those whose process is gone.
void remove_stale_temporaries(const std::string& target, std::string_view tag) {
  const std::filesystem::path prefix_path(vlmfig::io::temporary_prefix(target, tag));
  const std::filesystem::path dir = prefix_path.has_parent_path() ? prefix_path.parent_path() : ".";
  const std::string prefix = prefix_path.filename().string();
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());  // PID.RANDOM
    const auto dot = rest.find('.');
    const std::string pid_text = rest.substr(0, dot);
    if (dot == std::string::npos || pid_text.empty() || pid_text.size() > 9 ||
        pid_text.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const long pid = std::stol(pid_text);
    if (pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH && !e.is_symlink(ec))
      std::filesystem::remove(e.path(), ec);
  }
}

// The journal beside OUTPUT: OUTPUT.partial, or, when that name would pass
// the file system's 255 bytes, the output name cut and its checksum (the
// same name again on --resume).
std::string journal_path_for(const std::string& output) {
  const std::filesystem::path p(output);
  const std::string name = p.filename().string();
  if (name.size() + 8 <= 255) return output + ".partial";
  const std::string sum = vlmfig::io::record_checksum(name).substr(8);  // 16 hex digits
  const std::string cut = name.substr(0, 255 - 8 - 17) + "." + sum + ".partial";
  return (p.has_parent_path() ? p.parent_path() / cut : std::filesystem::path(cut)).string();
}

// Progress on stderr: one rewritten line on a terminal, else (--progress)
// at most one line a second.
class Progress {
 public:
  Progress(bool enabled, std::size_t total, std::size_t done)
      : enabled_(enabled), tty_(::isatty(2) != 0), total_(total), done_(done),
        start_(std::chrono::steady_clock::now()) {}
  void point_done() {
    ++done_;
    ++this_run_;
    if (!enabled_) {
      last_event_ = std::chrono::steady_clock::now();
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    const bool last = done_ >= total_;
    last_event_ = now;
    if (!tty_ && !last && now - last_print_ < std::chrono::seconds(1)) return;
    last_print_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    const std::string line = "vlmfig: " + vlmfig::io::format_progress(done_, total_, this_run_, s);
    if (tty_) std::cerr << "\r" << line << "\033[K" << (last ? "\n" : "") << std::flush;
    else std::cerr << line << "\n";
    shown_ = !last;
  }
  // After each wake pass of a point with a relaxed wake
  // (AnalysisHooks::on_wake_pass): a long point shows its passes and their
  // residual, and the first long pass gives a time estimate (printed even
  // without --progress unless --quiet). On a terminal the line is
  // rewritten; otherwise (--progress) every pass prints its line, so a log
  // holds the residual history of each point.
  void wake_pass(std::size_t index, int pass, int max_passes, double residual_deg, bool converged,
                 double tolerance_deg) {
    const auto now = std::chrono::steady_clock::now();
    const auto since = last_event_ == std::chrono::steady_clock::time_point{} ? start_ : last_event_;
    const double pass_s = std::chrono::duration<double>(now - since).count();
    last_event_ = now;
    if (!estimated_ && !quiet_ && pass_s >= 5.0) {
      estimated_ = true;
      const double point_s = pass_s * max_passes, left = point_s * static_cast<double>(total_ - done_);
      clear();
      std::cerr << "vlmfig: point " << index << ": wake pass " << pass << " took " << duration(pass_s)
                << "; at most " << max_passes << " passes a point (wake.max_iterations): up to "
                << duration(point_s) << " a point, " << duration(left) << " for the " << (total_ - done_)
                << " points left\n";
      shown_ = false;
    }
    if (!enabled_) return;
    last_print_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    char res[96];
    std::snprintf(res, sizeof res, "residual %.3g deg (tolerance %g)", residual_deg, tolerance_deg);
    const std::string line = "vlmfig: " + vlmfig::io::format_progress(done_, total_, this_run_, s) + "; point " +
                             std::to_string(index) + ": wake pass " + std::to_string(pass) + "/" +
                             std::to_string(max_passes) + ": " + res + (converged ? ", converged" : "") + " (" +
                             duration(pass_s) + ")";
    if (tty_) std::cerr << "\r" << line << "\033[K" << std::flush;
    else std::cerr << line << "\n";
    shown_ = true;
  }
  void set_quiet(bool q) { quiet_ = q; }
  std::size_t done_this_run() const noexcept { return this_run_; }
  // Before another message: end the progress line on a terminal.
  void clear() {
    if (enabled_ && tty_ && shown_) std::cerr << "\r\033[K";
  }
  void finish() {
    if (enabled_ && tty_ && shown_) std::cerr << "\n";
    shown_ = false;
  }

 private:
  bool enabled_, tty_;
  std::size_t total_, done_, this_run_ = 0;
  std::chrono::steady_clock::time_point start_, last_print_{}, last_event_{};
  bool shown_ = false, estimated_ = false, quiet_ = false;
  static std::string duration(double s) {
    char b[32];
    if (s < 60.0) std::snprintf(b, sizeof b, "%.1f s", s);
    else if (s < 3600.0) std::snprintf(b, sizeof b, "%.1f min", s / 60.0);
    else std::snprintf(b, sizeof b, "%.1f h", s / 3600.0);
    return b;
  }
};

// The command line again, shell-quoted, with --resume (the interrupt note).
std::string resume_command(const std::vector<std::string>& args) {
  std::string cmd;
  bool has_resume = false;
  for (const auto& a : args) {
    has_resume = has_resume || a == "--resume";
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789_-+=/.,:@%") == std::string::npos;
    std::string q = a;
    if (!plain) {
      q = "'";
      for (char ch : a) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
      q += "'";
    }
    cmd += (cmd.empty() ? "" : " ") + q;
  }
  return has_resume ? cmd : cmd + " --resume";
}

std::pair<CLI::App*, Runner> add_run(CLI::App& app, const Context& ctx) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "analyse a TOML case (docs/case-format.md; sweeps: docs/sweeps.md)");
  run->add_option("case", o->case_file, "case file (TOML; lengths in the case's unit, angles in degrees)")
      ->required();
  run->add_option("--format", o->format, "output format")
      ->check(CLI::IsMember({"json", "csv", "table"}))
      ->capture_default_str();
  run->add_option("-o,--output", o->output,
                  "output file (default: stdout); written atomically, completed points journalled in FILE.partial");
  run->add_option("--variant", o->variant, "start [model] from this preset, then apply the case's own [model] switches (default: the case's variant)")
      ->check(CLI::IsMember({"legacy", "reference"}));
  run->add_option("--method", o->method, "override [model] method: the engine (default: the case's)")
      ->check(CLI::IsMember({"vortex-lattice", "lifting-line"}));
  run->add_option("--solver", o->solver, "modern (C++) or fortran (vlmfig-legacy beside this binary)")
      ->check(CLI::IsMember({"modern", "fortran"}))
      ->capture_default_str();
  run->add_option("--threads", o->threads, "worker threads, 0 = all cores (results do not depend on it)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  run->add_option("--shard", o->shard,
                  "compute only shard K of N (1-based): sweep points with index % N == K-1; JSON output for "
                  "vlmfig merge (default: all points)");
  run->add_flag("--resume", o->resume,
                "continue an interrupted run from the journal OUTPUT.partial (needs -o; without a journal: start)");
  run->add_flag("--strict", o->strict,
                "exit 3 (after writing the output) when a point has a warning: relaxed wake not converged, or "
                "rcond < 1e-10");
  run->add_flag("--progress", o->progress, "show progress on stderr even when it is not a terminal");
  run->add_flag("--quiet", o->quiet, "no progress and no warnings on stderr (errors still; --strict still exits 3)");
  // --- views (VIEW) begin: options of --plot / --vtk (docs/views.md)
  struct ViewArgs {
    std::string plot_dir, vtk_dir, data_root;
    bool vtk_every_iteration = false;
  };
  static ViewArgs view_args;  // static: the runner below uses it without a capture
  run->add_option("--plot", view_args.plot_dir,
                  "also write SVG plots of the result into this directory (as vlmfig plot; created if needed)");
  run->add_option("--data-root", view_args.data_root,
                  "repository root with validation_data/ for --plot overlays (default: found from the current "
                  "directory, then from this executable)");
  run->add_option("--vtk", view_args.vtk_dir,
                  "also write ParaView views (.vtp/.pvd: lattice, control points, wake; case length unit) of every "
                  "point into this directory");
  run->add_flag("--vtk-every-iteration", view_args.vtk_every_iteration,
                "with --vtk: one file set per wake iteration (solve) of each point, and pNNNN.pvd per point");
  // --- views (VIEW) end
  const std::filesystem::path self = ctx.self;
  const std::vector<std::string> args = ctx.args;
  return {run, [o, self, args] {
            return guarded(o->case_file, [&] {
              using vlmfig::io::SweepError;
              std::string case_bytes;  // read once: a piped case has its bytes only once
              // --variant: the preset, then the case's own [model] switches (validated after both);
              // --method replaces [model] method.
              std::optional<vlmfig::Method> method;
              if (!o->method.empty())
                method = o->method == "lifting-line" ? vlmfig::Method::lifting_line : vlmfig::Method::vortex_lattice;
              vlmfig::Case c =
                  vlmfig::io::read_case_file(o->case_file, &case_bytes, variant_override(o->variant), method);
              if (c.method == vlmfig::Method::lifting_line && o->solver == "fortran")
                throw SweepError("--solver fortran runs the 1990 vortex lattice only, not [model] method = "
                                 "\"lifting_line\"");
              if (!o->quiet)
                for (const auto& w : method_warnings(c)) std::cerr << "vlmfig: warning: " << w << "\n";
              const bool to_file = !o->output.empty() && o->output != "-";
              std::optional<vlmfig::io::ShardSpec> shard;
              if (!o->shard.empty()) shard = vlmfig::io::parse_shard(o->shard);
              if (o->resume && !to_file)
                throw SweepError("--resume needs -o FILE (the journal is FILE.partial)");
              if (o->solver == "fortran" && (shard || o->resume))
                throw SweepError("--shard and --resume work with --solver modern only");
              if (shard && o->format != "json")
                throw SweepError("--shard needs --format json (vlmfig merge joins JSON shard outputs; it can "
                                 "write csv or table)");
              Output out(o->output);  // an unwritable path fails here, before any computation
              out.refuse_input(o->case_file);
              if (o->resume && !out.is_file())
                throw SweepError("--resume needs -o FILE naming a regular file (the journal is FILE.partial); " +
                                 o->output + " is a device, FIFO or file descriptor, written into without a journal");
              vlmfig::set_thread_count(o->threads);

              const std::size_t total = vlmfig::operating_points(c).size();
              vlmfig::io::ResultMeta meta;
              meta.case_fingerprint = vlmfig::io::case_fingerprint(case_bytes, c.model.variant,
                                                                   c.method == vlmfig::Method::lifting_line
                                                                       ? o->solver + "+lifting_line"
                                                                       : o->solver,
                                                                   VLMFIG_VERSION);
              if (shard) meta.shard = vlmfig::io::ShardInfo{shard->index, shard->count, total};
              meta.title = c.title;
              meta.model = vlmfig::io::model_json(c.model);

              // The journal of completed points (with -o FILE and the modern solver).
              std::vector<vlmfig::PointResult> kept;
              std::unique_ptr<vlmfig::io::JournalWriter> journal;
              const std::string journal_path = journal_path_for(o->output);
              std::atomic<std::size_t> journalled{0};  // points in the journal (the interrupt note)
              if (out.is_file() && o->solver == "modern") {
                vlmfig::io::JournalHeader header{meta.case_fingerprint, meta.shard, total};
                std::string initial = vlmfig::io::journal_header_line(header) + "\n";
                bool journal_exists = std::filesystem::exists(journal_path);
                if (journal_exists && vlmfig::io::journal_in_use(journal_path))
                  throw SweepError(journal_path + " is being written by another vlmfig run (it holds the lock); "
                                                  "wait for it, or give another -o");
                if (journal_exists && !o->resume) {
                  // A journal with no point (a run stopped before its first)
                  // keeps nothing: replaced, not in the way.
                  bool holds_points = true;
                  try {
                    holds_points = !vlmfig::io::parse_journal(read_bytes(journal_path), journal_path).points.empty();
                  } catch (const SweepError&) {
                  }
                  if (holds_points)
                    throw SweepError(journal_path + " exists (an interrupted run): pass --resume to continue it, "
                                                    "or delete it to start afresh");
                  journal_exists = false;
                }
                if (journal_exists) {
                  const auto jr = vlmfig::io::parse_journal(read_bytes(journal_path), journal_path);
                  if (jr.header.case_fingerprint != header.case_fingerprint)
                    throw SweepError(journal_path + ": written for case fingerprint " + jr.header.case_fingerprint +
                                     ", this run is " + header.case_fingerprint +
                                     " (case file, variant, solver or program version changed); delete it to "
                                     "start afresh");
                  const auto shard_text = [](const std::optional<vlmfig::io::ShardInfo>& s) {
                    return s ? std::to_string(s->index) + "/" + std::to_string(s->count) : std::string("none");
                  };
                  if (jr.header.total_points != total || shard_text(jr.header.shard) != shard_text(meta.shard))
                    throw SweepError(journal_path + ": written for shard " + shard_text(jr.header.shard) + " of " +
                                     std::to_string(jr.header.total_points) + " points, this run is shard " +
                                     shard_text(meta.shard) + " of " + std::to_string(total) + " points");
                  std::vector<bool> have(total, false);
                  const auto sweep = vlmfig::operating_points(c);
                  for (const auto& p : jr.points) {
                    if (p.index >= total || (shard && !vlmfig::io::in_shard(p.index, *shard)) || have[p.index])
                      throw SweepError(journal_path + ": point " + std::to_string(p.index) +
                                       " is out of place (beyond the sweep, outside the shard or repeated); "
                                       "delete it to start afresh");
                    if (const std::string m = vlmfig::io::operating_point_mismatch(p, sweep[p.index]); !m.empty())
                      throw SweepError(journal_path + ": point " + std::to_string(p.index) + " has " + m +
                                       " at that index; delete it to start afresh");
                    have[p.index] = true;
                    kept.push_back(p);
                    initial += vlmfig::io::journal_point_line(p) + "\n";
                  }
                  remove_stale_temporaries(out.target(), ".tmp");
                  remove_stale_temporaries(journal_path, ".new");
                  if (!o->quiet)
                    std::cerr << "vlmfig: resuming from " << journal_path << ": " << kept.size()
                              << " points already done"
                              << (jr.dropped_incomplete_tail ? " (an incomplete last line dropped)" : "") << "\n";
                } else if (o->resume && !o->quiet) {
                  std::cerr << "vlmfig: no journal " << journal_path << "; starting from the first point\n";
                }
                journal = std::make_unique<vlmfig::io::JournalWriter>(journal_path, initial);
                journalled = kept.size();
                set_interrupt_note("; ", &journalled,
                                   " of " + std::to_string(total) + " points are journalled in " + journal_path +
                                       "; continue with:\n  " + resume_command(args) + "\n");
              } else {
                set_interrupt_note(out.is_file() ? "; no journal (--solver fortran); nothing kept\n"
                                                 : "; no journal without -o FILE (a regular file); nothing kept\n",
                                   nullptr, "");
              }

              std::vector<bool> done(total, false);
              for (const auto& p : kept) done[p.index] = true;
              const std::size_t todo = shard ? vlmfig::io::shard_size(total, *shard) : total;
              const bool progress_enabled = !o->quiet && (o->progress || ::isatty(2));
              Progress progress(progress_enabled, todo, kept.size());
              auto warn = [&](const vlmfig::PointResult& p) {
                if (o->quiet) return;
                for (const auto& w : vlmfig::io::point_warnings(p, c.wake, c.model)) {
                  progress.clear();
                  std::cerr << "vlmfig: warning: " << w << "\n";
                }
                if (p.lifting_line && !p.lifting_line->converged) {
                  progress.clear();
                  std::cerr << "vlmfig: warning: point " << p.index << ": the lifting line's Newton iteration did not "
                            << "converge in " << p.lifting_line->iterations << " steps (residual "
                            << p.lifting_line->residual << " in section CL)\n";
                }
              };
              if (!o->quiet)
                for (const auto& w : vlmfig::io::case_warnings(c)) std::cerr << "vlmfig: warning: " << w << "\n";
              for (const auto& p : kept) warn(p);

              vlmfig::AnalysisHooks hooks;
              hooks.select = [&](std::size_t i) { return !done[i] && (!shard || vlmfig::io::in_shard(i, *shard)); };
              hooks.on_point = [&](const vlmfig::PointResult& p) {
                if (journal) {
                  journal->append(vlmfig::io::journal_point_line(p));
                  ++journalled;
                }
                warn(p);
                progress.point_done();
              };

              // --- views (VIEW) begin: check the view directories before computing; record every solve
              std::unique_ptr<vlmfig::io::VtkViews> vtk_views;
              {
                std::string view_error;
                try {
                  if (!view_args.plot_dir.empty()) {
                    view_error = "--plot: ";
                    vlmfig::io::require_writable_directory(view_args.plot_dir);
                  }
                  view_error = "--data-root " + view_args.data_root + ": ";
                  if (!view_args.data_root.empty() &&
                      !std::filesystem::is_directory(std::filesystem::path(view_args.data_root) / "validation_data"))
                    throw std::runtime_error("no validation_data/ directory there");
                  view_error = "--vtk-every-iteration: ";
                  if (view_args.vtk_every_iteration && view_args.vtk_dir.empty())
                    throw std::runtime_error("needs --vtk DIR");
                  view_error = "--vtk: ";
                  if (!view_args.vtk_dir.empty())
                    vtk_views = std::make_unique<vlmfig::io::VtkViews>(
                        c, view_args.vtk_dir, vlmfig::io::VtkViewOptions{view_args.vtk_every_iteration, true});
                } catch (const std::exception& e) {
                  if (journal && kept.empty()) journal->remove();  // no header-only journal left behind
                  throw OutputError(view_error + e.what());
                }
              }
              if (vtk_views)
                hooks.on_solve = [&vtk_views](std::size_t i, int it, const vlmfig::Lattice& l, const vlmfig::Wake& w,
                                              const Eigen::VectorXd& g) { vtk_views->on_solve(i, it, l, w, g); };
              const vlmfig::LatticeOptions ran = vlmfig::effective_lattice(c);
              const long panels = static_cast<long>(ran.chordwise) * ran.spanwise;
              if (!o->quiet && panels >= 2500)
                std::cerr << "vlmfig: a " << ran.chordwise << " x " << ran.spanwise << " lattice ("
                          << panels << " panels): each wake pass assembles and factorises a dense system of that "
                             "size; the time of the first long pass gives an estimate"
                          << (progress_enabled ? "" : " (--progress shows every pass)") << "\n";
              // Progress inside a point: each wake pass and its residual.
              progress.set_quiet(o->quiet);
              if (c.wake.model == vlmfig::WakeModel::relaxed) {
                const int max_it = vlmfig::wake_max_iterations(c);
                const double tol = c.wake.tolerance_deg;
                hooks.on_wake_pass = [&progress, max_it, tol](std::size_t i, int pass, double residual_deg,
                                                              bool converged) {
                  progress.wake_pass(i, pass, max_it, residual_deg, converged, tol);
                };
              }
              // --- views (VIEW) end
              vlmfig::Result r;
              if (o->solver == "fortran") {
                r = vlmfig::io::run_fortran(c, vlmfig::io::locate_legacy_executable(self));
                for (std::size_t i = 0; i < r.points.size(); ++i) {
                  r.points[i].index = i;
                  warn(r.points[i]);
                }
              } else {
                try {
                  r = vlmfig::analyze_case(c, hooks);  // [model] method
                } catch (...) {
                  // Keep a journal that holds work; drop one with only its header.
                  if (journal && kept.empty() && progress.done_this_run() == 0) journal->remove();
                  throw;
                }
              }
              progress.finish();
              r.points.insert(r.points.end(), kept.begin(), kept.end());
              std::stable_sort(r.points.begin(), r.points.end(),
                               [](const auto& a, const auto& b) { return a.index < b.index; });
              const std::string text = o->format == "json"  ? vlmfig::io::write_json_meta(r, meta)
                                       : o->format == "csv" ? vlmfig::io::write_csv(r)
                                                            : vlmfig::io::write_table(r);
              try {
                out.commit(text);
              } catch (const OutputError& e) {
                if (!journal) throw;
                throw OutputError(std::string(e.what()) + "; the " + std::to_string(journalled.load()) +
                                  " computed points are kept in " + journal_path + ": free space, then " +
                                  resume_command(args));
              }
              clear_interrupt_note();
              if (journal) journal->remove();
              // --- views (VIEW) begin: write the plots and views of the result
              if (vtk_views) vtk_views->finish(r);  // re-solves points not computed here (resumed, fortran)
              if (!view_args.plot_dir.empty()) {
                vlmfig::plot::PlotOptions po;
                po.shape = vlmfig::plot::planform_shape(c);
                po.data_root = !view_args.data_root.empty() ? std::filesystem::path(view_args.data_root)
                               : vlmfig::report::find_repository_root(std::filesystem::current_path());
                if (po.data_root.empty()) po.data_root = vlmfig::report::find_repository_root(self.parent_path());
                po.title = !c.title.empty() ? c.title : std::filesystem::path(o->case_file).filename().string();
                const auto set = vlmfig::plot::make_sweep_plots(vlmfig::io::to_json(r), po);
                if (!o->quiet) {
                  for (const auto& n : set.notes) std::cerr << "vlmfig: plot: " << n << "\n";
                  for (const auto& n : set.skipped) std::cerr << "vlmfig: plot: skipped " << n << "\n";
                }
                vlmfig::plot::write_plot_set(set, view_args.plot_dir);
              }
              // --- views (VIEW) end
              std::size_t flagged = 0;
              for (const auto& p : r.points) flagged += vlmfig::io::point_warnings(p, c.wake, c.model).empty() ? 0 : 1;
              if (flagged && !o->quiet)
                std::cerr << "vlmfig: " << flagged << " of " << r.points.size() << " points have warnings"
                          << (o->strict ? " (--strict: exit 3)" : "") << "\n";
              return flagged && o->strict ? 3 : 0;
            });
          }};
}
VLMFIG_REGISTER_COMMAND(10, add_run);

}  // namespace
}  // namespace vlmfig::cli
