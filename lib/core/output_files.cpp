#include "core/output_files.h"

#include <fcntl.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX sigaction, SIGHUP live here, not in <csignal>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <stdexcept>

#include "core/input_error.h"

namespace cm {

// ---- temporaries removed by a signal handler ------------------------------------------------
// A fixed table of C strings: the handler only reads it, unlinks and re-raises (async-signal-safe).
namespace {

constexpr int kSlots = 64;
constexpr int kPathLen = 4096;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr int kNumSignals = sizeof kSignals / sizeof kSignals[0];

char g_paths[kSlots][kPathLen];
volatile sig_atomic_t g_used[kSlots];
struct sigaction g_previous[kNumSignals];
int g_registered = 0;  // guarded by g_mutex
std::mutex g_mutex;

extern "C" void remove_temporaries_and_reraise(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i]) {
      ::unlink(g_paths[i]);
      g_used[i] = 0;
    }
  for (int k = 0; k < kNumSignals; ++k)
    if (kSignals[k] == sig) ::sigaction(sig, &g_previous[k], nullptr);
  ::raise(sig);  // delivered with the previous action (default: terminate) once this returns
}

// Registers path for removal on a signal; returns the slot, or -1 when the table is full.
int register_temporary(const std::string& path) {
  if (path.size() >= static_cast<size_t>(kPathLen)) return -1;
  std::lock_guard<std::mutex> lock(g_mutex);
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i]) continue;
    std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
    g_used[i] = 1;
    if (g_registered++ == 0) {
      struct sigaction sa {};
      sa.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&sa.sa_mask);
      for (int k = 0; k < kNumSignals; ++k) ::sigaction(kSignals[k], &sa, &g_previous[k]);
    }
    return i;
  }
  return -1;
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  g_used[slot] = 0;
  if (--g_registered == 0)
    for (int k = 0; k < kNumSignals; ++k) ::sigaction(kSignals[k], &g_previous[k], nullptr);
}

// ---- path resolution -----------------------------------------------------------------------

std::string dir_of(const std::string& p) {
  const size_t slash = p.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : p.substr(0, slash);
}

std::string base_of(const std::string& p) {
  const size_t slash = p.find_last_of('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

bool real_path(const std::string& p, std::string& out) {
  char buf[PATH_MAX];
  if (!::realpath(p.c_str(), buf)) return false;
  out = buf;
  return true;
}

std::string join(const std::string& dir, const std::string& name) { return dir == "/" ? "/" + name : dir + "/" + name; }

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISFIFO(m)) return "a FIFO (named pipe)";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

}  // namespace

struct OutputFiles::Planned {
  NamedPath given;
  bool to_stdout = false;
  std::string target;  // resolved: symlinks followed, absolute
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  mode_t mode = 0;
  std::string tmp;  // the temporary while written, else empty
  int slot = -1;
};

namespace {

using Planned = OutputFiles::Planned;

[[noreturn]] void refuse(const NamedPath& o, const std::string& why) {
  throw_input_error(o.path, 0, (o.option.empty() ? "output" : o.option) + ": " + why + "; nothing was written");
}

// Where writing `o` ends up: follows symlinks (also dangling ones, whose target is created),
// checks the target is a writable regular file or a new name in a writable folder.
Planned resolve_output(const NamedPath& o) {
  Planned p;
  p.given = o;
  if (o.path == "-") {
    if (!o.stdout_allowed) refuse(o, "'-' (standard output) is not supported for this output");
    p.to_stdout = true;
    return p;
  }
  if (o.path.empty() || o.path.back() == '/' || base_of(o.path) == "." || base_of(o.path) == "..")
    refuse(o, "expected a file name, got a folder");
  std::string path = o.path;
  for (int hops = 0;; ++hops) {
    struct stat ls {};
    if (::lstat(path.c_str(), &ls) != 0) {
      if (errno != ENOENT) refuse(o, std::string("cannot access the output (") + std::strerror(errno) + ")");
      break;  // a new file
    }
    if (!S_ISLNK(ls.st_mode)) break;
    if (hops == 40) refuse(o, "too many levels of symbolic links");
    char buf[PATH_MAX];
    const ssize_t n = ::readlink(path.c_str(), buf, sizeof buf - 1);
    if (n < 0) refuse(o, std::string("cannot read the symbolic link (") + std::strerror(errno) + ")");
    buf[n] = 0;
    path = buf[0] == '/' ? std::string(buf) : join(dir_of(path), buf);
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode))
      refuse(o, std::string("the output exists and is ") + kind_of(st.st_mode) + ": outputs must be regular files");
    if (!real_path(path, p.target)) refuse(o, std::string("cannot resolve the path (") + std::strerror(errno) + ")");
    if (::access(p.target.c_str(), W_OK) != 0) refuse(o, "the output exists and is read-only");
    p.exists = true;
    p.dev = st.st_dev;
    p.ino = st.st_ino;
    p.mode = st.st_mode;
  } else {
    std::string dir;
    if (!real_path(dir_of(path), dir)) refuse(o, "the folder '" + dir_of(path) + "' does not exist");
    p.target = join(dir, base_of(path));
  }
  const std::string dir = dir_of(p.target);
  struct stat ds {};
  if (::stat(dir.c_str(), &ds) != 0 || !S_ISDIR(ds.st_mode)) refuse(o, "'" + dir + "' is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) refuse(o, "the folder '" + dir + "' is not writable");
  return p;
}

std::string describe(const NamedPath& n) {
  return (n.option.empty() ? std::string("the input") : n.option) + " ('" + n.path + "')";
}

// "<dir>/<stem>.tmp-<pid>-<k><ext>", created exclusively so that no other file is overwritten.
std::string create_temporary(const Planned& p) {
  std::string dir, name;
  if (p.to_stdout) {
    const char* t = std::getenv("TMPDIR");
    dir = t && *t ? t : "/tmp";
    name = "corticomap-stdout";
  } else {
    dir = dir_of(p.target);
    name = base_of(p.target);
  }
  const size_t dot = name.find('.', 1);
  const std::string stem = dot == std::string::npos ? name : name.substr(0, dot);
  const std::string ext = dot == std::string::npos ? "" : name.substr(dot);
  static int counter = 0;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    std::string leaf = stem;
    leaf += ".tmp-" + std::to_string(::getpid());
    leaf += "-" + std::to_string(counter++);
    leaf += ext;
    std::string tmp = join(dir, leaf);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return tmp;
    }
    if (errno != EEXIST) break;
  }
  throw_input_error(p.given.path, 0, "cannot create a temporary file in '" + dir + "' (" + std::strerror(errno) + ")");
}

thread_local std::vector<OutputFiles*> t_active;

}  // namespace

OutputFiles::OutputFiles(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  struct Input {
    NamedPath given;
    std::string real;
    struct stat st;
  };
  std::vector<Input> ins;
  for (const auto& in : inputs) {
    if (in.path.empty() || in.path == "-") continue;
    Input x{in, {}, {}};
    if (::stat(in.path.c_str(), &x.st) != 0 || !real_path(in.path, x.real)) continue;
    ins.push_back(x);
  }
  for (const auto& o : outputs) {
    if (o.path.empty()) continue;
    Planned p = resolve_output(o);
    if (!p.to_stdout) {
      for (const auto& in : ins)
        if (p.target == in.real || (p.exists && p.dev == in.st.st_dev && p.ino == in.st.st_ino))
          refuse(o, "is the same file as the input " + describe(in.given) +
                        ": writing it would destroy the input; choose another output file");
      for (const auto& q : planned_)
        if (!q.to_stdout && (p.target == q.target || (p.exists && q.exists && p.dev == q.dev && p.ino == q.ino)))
          refuse(o, "is the same file as the output " + describe(q.given) + ": give each output its own file");
    } else {
      for (const auto& q : planned_)
        if (q.to_stdout) refuse(o, "only one output can go to standard output ('-'); " + describe(q.given) + " does");
    }
    planned_.push_back(std::move(p));
  }
  t_active.push_back(this);
}

OutputFiles::~OutputFiles() {
  for (auto& p : planned_)
    if (!p.tmp.empty()) {
      ::unlink(p.tmp.c_str());
      unregister_temporary(p.slot);
    }
  for (auto it = t_active.rbegin(); it != t_active.rend(); ++it)
    if (*it == this) {
      t_active.erase(std::next(it).base());
      break;
    }
}

void OutputFiles::write(const std::string& path, const std::function<void(const std::string&)>& write) {
  Planned* p = nullptr;
  for (auto& q : planned_)
    if (q.given.path == path) p = &q;
  if (!p) throw std::logic_error("output '" + path + "' was not declared in the run's OutputFiles");
  if (committed_) throw std::logic_error("output '" + path + "' written after commit()");
  if (!p->tmp.empty()) {
    ::unlink(p->tmp.c_str());
    unregister_temporary(p->slot);
    p->tmp.clear();
  }
  const std::string tmp = create_temporary(*p);
  p->slot = register_temporary(tmp);
  p->tmp = tmp;
  try {
    write(tmp);
  } catch (...) {
    ::unlink(tmp.c_str());
    unregister_temporary(p->slot);
    p->tmp.clear();
    throw;
  }
}

void OutputFiles::commit() {
  for (auto& p : planned_) {
    if (p.tmp.empty()) continue;
    if (p.to_stdout) {
      std::ifstream f(p.tmp, std::ios::binary);
      std::cout << f.rdbuf();
      std::cout.flush();
      ::unlink(p.tmp.c_str());
    } else {
      if (p.exists) ::chmod(p.tmp.c_str(), p.mode & 07777);  // a replaced file keeps its permissions
      if (::rename(p.tmp.c_str(), p.target.c_str()) != 0)
        throw_input_error(p.given.path, 0,
                          std::string("cannot move the output into place (") + std::strerror(errno) + ")");
    }
    unregister_temporary(p.slot);
    p.tmp.clear();
  }
  committed_ = true;
}

void write_output(const std::string& path, const std::function<void(const std::string&)>& write) {
  if (!t_active.empty()) {
    t_active.back()->write(path, write);
    return;
  }
  OutputFiles one({}, {{"", path}});
  one.write(path, write);
  one.commit();
}

void write_output_text(const std::string& path, const std::string& text) {
  write_output(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw_input_error(path, 0, "cannot create output file (is the folder writable?)");
    f << text;
    f.close();
    if (!f) throw_input_error(path, 0, "writing the output file failed (disk full?)");
  });
}

}  // namespace cm
