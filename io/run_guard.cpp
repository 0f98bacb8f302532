#include "io/run_guard.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "blocks/error.hpp"

namespace hopf {
namespace fs = std::filesystem;

namespace {

constexpr size_t kNote = 4096;
char g_notes[2][kNote] = {};        // the handler's line: written into the one not in use, then published
std::atomic<int> g_note{-1};        // which of g_notes is finished (-1: none)
char g_lock_file[kNote] = {};       // DIR/.hopf.lock while this process holds it
volatile sig_atomic_t g_caught = 0;
bool g_speaks = false;
int g_dir_fd = -1;                  // the locked folder (kept open: closing it releases the lock)
std::string g_dir;

void put(const char* s) {
  size_t n = std::strlen(s);
  while (n > 0) {
    const ssize_t w = ::write(STDERR_FILENO, s, n);
    if (w <= 0) return;
    s += w, n -= size_t(w);
  }
}

extern "C" void on_signal(int sig) {
  if (g_caught) _exit(128 + sig);  // a second signal: at once
  g_caught = 1;
  if (g_speaks) {
    put(sig == SIGINT ? "hopf: interrupted by SIGINT; " : "hopf: interrupted by SIGTERM; ");
    const int k = g_note.load();
    put(k >= 0 ? g_notes[k] : "nothing was written");
    put("\n");
  }
  if (g_lock_file[0]) ::unlink(g_lock_file);
  _exit(128 + sig);
}

void remove_lock_file() {
  if (g_lock_file[0]) ::unlink(g_lock_file);
  g_lock_file[0] = 0;
}

std::string read_holder(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

std::string shell_command(int argc, char** argv) {
  std::string out;
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    const bool plain = !a.empty() && a.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./:=,+-@%") ==
                                         std::string::npos;
    if (k) out += ' ';
    if (plain) {
      out += a;
    } else {
      out += '\'';
      for (char ch : a) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
      out += '\'';
    }
  }
  return out;
}

void claim_output_dir(const std::string& dir) {
  if (g_dir_fd >= 0 && g_dir == dir) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError("output folder '" + dir + "': cannot create it (" + ec.message() + ")");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw InputError("output folder '" + dir + "': cannot open it (" + std::strerror(errno) + ")");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err != EWOULDBLOCK) throw InputError("output folder '" + dir + "': cannot lock it (" + std::strerror(err) + ")");
    const std::string holder = read_holder((fs::path(dir) / ".hopf.lock").string());
    throw InputError("output folder '" + dir + "' is in use by another run (" + (holder.empty() ? "starting up" : holder) +
                     "): wait for it to end, or choose another --out");
  }
  if (g_dir_fd >= 0) ::close(g_dir_fd);
  g_dir_fd = fd, g_dir = dir;
}

void hold_output_dir(const std::string& command_line) {
  if (g_dir_fd < 0) throw InternalError("hold_output_dir without claim_output_dir");
  const std::string path = (fs::path(g_dir) / ".hopf.lock").string();
  if (fs::exists(path)) {  // we hold the lock, so its writer is gone
    const std::string holder = read_holder(path);
    std::fprintf(stderr, "hopf: output folder '%s': taking it over from a run that ended without releasing it (%s)\n",
                 g_dir.c_str(), holder.empty() ? "no holder recorded" : holder.c_str());
  }
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  {
    std::ofstream out(path, std::ios::trunc);
    if (!out) throw InternalError("output folder '" + g_dir + "': cannot write " + path);
    out << "host " << host << ", process " << ::getpid() << ": " << command_line << "\n";
  }
  if (path.size() < kNote) {
    std::snprintf(g_lock_file, kNote, "%s", path.c_str());
    static const bool registered = (std::atexit(remove_lock_file), true);
    (void)registered;
  }
}

void install_interrupt_handlers(bool speaks) {
  g_speaks = speaks;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigset_t both;  // a parent may have blocked them (a test driver does): unblocked, or they wait for the end
  sigemptyset(&both);
  sigaddset(&both, SIGINT);
  sigaddset(&both, SIGTERM);
  pthread_sigmask(SIG_UNBLOCK, &both, nullptr);
}

void set_interrupt_note(const std::string& note) {
  const int next = g_note.load() == 0 ? 1 : 0;
  std::snprintf(g_notes[next], kNote, "%s", note.c_str());
  g_note.store(next);
}

}  // namespace hopf
