// tiltwing: plan, simulate and show tiltwing VTOL transitions.
#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>
#include <streambuf>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "eval/versions.h"
#include "common/cancellation.h"

namespace {

// SIGINT / SIGTERM / SIGHUP (and SIGPIPE, should it be delivered anyway): the first asks the long loops to stop (they unwind, removing temporaries, and the
// command exits 130); a second one, for a loop that does not poll, ends the process at once
extern "C" void onSignal(int sig) {
  if (!tiltwing::cancelRequested()) {
    tiltwing::requestCancel(sig);
    return;
  }
  static const char kMsg[] = "\ntiltwing: second signal: stopping now (temporary files may remain)\n";
  const ssize_t ignored = ::write(STDERR_FILENO, kMsg, sizeof(kMsg) - 1);
  (void)ignored;
  ::_exit(tiltwing::kExitInterrupted);
}

void installSignalHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a stop is polled for, so interrupted system calls just resume
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);  // a closed terminal or ssh session
  // the default actions of these two kill the process mid-write, leaving its temporaries: ignored,
  // a write to a closed pipe fails with EPIPE (a clean stop, StopOnEpipe below) and one beyond
  // `ulimit -f` with EFBIG (an output failure, exit 5)
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
}

// stdout / stderr, unbuffered, straight to the descriptor: when its reader is gone (`| head`), the
// EPIPE requests a stop like SIGPIPE would, and later output is dropped instead of failing the stream
class StopOnEpipe : public std::streambuf {
 public:
  explicit StopOnEpipe(int fd) : fd_(fd) {}

 protected:
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    std::streamsize left = n;
    while (left > 0 && !gone_) {
      const ssize_t w = ::write(fd_, s, static_cast<size_t>(left));
      if (w < 0 && errno == EINTR) continue;
      if (w < 0 && errno == EPIPE) {
        gone_ = true;
        if (!tiltwing::cancelRequested()) tiltwing::requestCancel(SIGPIPE);
        break;
      }
      if (w <= 0) return n - left;  // another error: the stream reports it as before
      s += w;
      left -= w;
    }
    return n;
  }
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }

 private:
  int fd_;
  bool gone_ = false;
};

void usage(std::ostream& o) {
  o << "usage: tiltwing COMMAND [ARGS]   (tiltwing COMMAND --help: that command's usage; tiltwing --version)\n\n"
       "commands:\n";
  for (const auto& c : tiltwing::commands()) o << "  " << c.usage << "\n      " << c.summary << "\n";
  o << "\nexit codes: 0 ok, 1 checks failed, 2 bad input, 3 planning failed, 4 simulation failed,\n"
       "            5 output failed, 6 controller plugin failed, 10 internal error, 130 interrupted\n";
}

}  // namespace

int main(int argc, char** argv) {
  installSignalHandlers();
  // never destroyed: the standard streams are flushed after main's statics are gone
  std::cout.flush();
  std::cout.rdbuf(new StopOnEpipe(STDOUT_FILENO));
  std::cerr.rdbuf(new StopOnEpipe(STDERR_FILENO));
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    usage(std::cerr);
    return tiltwing::kExitBadInput;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage(std::cout);
    return tiltwing::kExitOk;
  }
  if (args[0] == "--version" || args[0] == "version") {
    std::cout << tiltwing::versionText();
    return tiltwing::kExitOk;
  }
  for (const auto& c : tiltwing::commands()) {
    if (args[0] == c.name) {
      return tiltwing::runGuarded(c, std::vector<std::string>(args.begin() + 1, args.end()));
    }
  }
  std::cerr << "tiltwing: unknown command '" << args[0] << "'\n";
  usage(std::cerr);
  return tiltwing::kExitBadInput;
}
