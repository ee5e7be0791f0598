// The time an executive waits for `stn dispatch --observe -` to answer one observed event.
//   observe_latency OBSERVATIONS STN PLAN
// OBSERVATIONS holds `EVENT TIME` lines (a whole run of PLAN). The program starts
// `STN dispatch --observe - --format json PLAN`, reads its first line (the enabled set), then
// sends one observation at a time and waits for its answer (one JSON line each), timing each
// round trip. It prints `answered N median_us P99_us max_us`; exit 1 if stn refused one.
//   observe_latency OBSERVATIONS --echo
// times the same round trips with a child that answers each line at once: the floor that
// the pipes and the scheduler set, whatever the program.
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

/// Reads from `fd` until a whole line is in `pending`; returns it without its end.
bool read_line(int fd, std::string& pending, std::string& line) {
  for (;;) {
    if (const auto end = pending.find('\n'); end != std::string::npos) {
      line = pending.substr(0, end);
      pending.erase(0, end + 1);
      return true;
    }
    char buffer[1 << 16];
    const auto got = ::read(fd, buffer, sizeof buffer);
    if (got <= 0) return false;
    pending.append(buffer, static_cast<std::size_t>(got));
  }
}

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const auto wrote = ::write(fd, text.data() + done, text.size() - done);
    if (wrote <= 0) return false;
    done += static_cast<std::size_t>(wrote);
  }
  return true;
}

/// The --echo child: a first line, then one answer per line read.
[[noreturn]] void echo_lines() {
  std::string pending, line;
  write_all(1, "{}\n");
  while (read_line(0, pending, line)) write_all(1, "{}\n");
  _exit(0);
}

}  // namespace

int main(int argc, char** argv) {
  const bool echo = argc == 3 && std::string(argv[2]) == "--echo";
  if (argc != 4 && !echo) {
    std::fprintf(stderr, "usage: observe_latency OBSERVATIONS (STN PLAN | --echo)\n");
    return 2;
  }
  std::vector<std::string> observations;
  std::ifstream in(argv[1]);
  for (std::string line; std::getline(in, line);) observations.push_back(line + "\n");
  int to_stn[2], from_stn[2];
  if (::pipe(to_stn) != 0 || ::pipe(from_stn) != 0) return 2;
  const pid_t child = ::fork();
  if (child == 0) {
    ::dup2(to_stn[0], 0), ::dup2(from_stn[1], 1);
    ::close(to_stn[1]), ::close(from_stn[0]);
    if (echo) echo_lines();
    ::execl(argv[2], argv[2], "dispatch", "--observe", "-", "--format", "json", argv[3], nullptr);
    _exit(127);
  }
  ::close(to_stn[0]), ::close(from_stn[1]);
  std::string pending, line;
  if (!read_line(from_stn[0], pending, line)) return 2;  // the enabled set, once
  std::vector<double> micros;
  bool refused = false;
  for (const auto& observation : observations) {
    const auto start = std::chrono::steady_clock::now();
    if (!write_all(to_stn[1], observation) || !read_line(from_stn[0], pending, line)) break;
    micros.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
    refused = refused || line.starts_with("{\"refused\"");
  }
  ::close(to_stn[1]);
  while (read_line(from_stn[0], pending, line)) {
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  if (micros.empty()) return 2;
  std::sort(micros.begin(), micros.end());
  const auto at = [&](double q) {
    return micros[static_cast<std::size_t>(q * (micros.size() - 1))];
  };
  std::printf("answered %zu median_us %.1f p99_us %.1f max_us %.1f\n", micros.size(), at(0.5),
              at(0.99), micros.back());
  return refused ? 1 : 0;
}
