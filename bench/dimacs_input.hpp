// The peers' DIMACS reader: just enough to load the files that `stn gen --to dimacs` writes
// (`p sp N M`, `a U V W`; other lines skipped). Benchmark code, not part of stn.
#pragma once

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

struct DimacsArc {
  int from, to;
  long long weight;
};

struct DimacsGraph {
  int nodes = 0;
  std::vector<DimacsArc> arcs;
};

inline DimacsGraph read_dimacs_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot open %s\n", path);
    std::exit(2);
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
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
