// The peers' DIMACS reader: just enough to load the files that `stn gen --to dimacs` writes
// (`p sp N M`, `a U V W`; other lines skipped), read as the first peers did or in one read().
// Benchmark code, not part of stn.
#pragma once

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

struct DimacsArc {
  int from, to;
  long long weight;
};

struct DimacsGraph {
  int nodes = 0;
  std::vector<DimacsArc> arcs;
};

/// The arcs of a DIMACS text, parsed with from_chars.
inline DimacsGraph parse_dimacs(std::string_view text) {
  DimacsGraph g;
  const char* p = text.data();
  const char* end = p + text.size();
  auto number = [&](auto& value) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    p = std::from_chars(p, end, value).ptr;
  };
  while (p < end) {
    if (*p == 'p') {
      p += 4;  // "p sp"
      long long m = 0;
      number(g.nodes);
      number(m);
      g.arcs.reserve(static_cast<std::size_t>(m));
    } else if (*p == 'a') {
      ++p;
      DimacsArc a{};
      number(a.from);
      number(a.to);
      number(a.weight);
      --a.from, --a.to;
      g.arcs.push_back(a);
    }
    while (p < end && *p != '\n') ++p;
    ++p;
  }
  return g;
}

inline void cannot_open(const char* path) {
  std::fprintf(stderr, "cannot open %s\n", path);
  std::exit(2);
}

/// The first peers' reading: the file copied through a stringstream.
inline DimacsGraph read_dimacs_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) cannot_open(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_dimacs(buffer.str());
}

/// As a good engineer reads a file: its size, then one read() into one buffer.
inline DimacsGraph read_dimacs_file_once(const char* path) {
  const int fd = ::open(path, O_RDONLY);
  struct stat info {};
  if (fd < 0 || ::fstat(fd, &info) != 0) cannot_open(path);
  std::string text(static_cast<std::size_t>(info.st_size), '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const auto n = ::read(fd, text.data() + got, text.size() - got);
    if (n <= 0) cannot_open(path);
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return parse_dimacs(text);
}
