#include <doctest/doctest.h>

#include <random>

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "stn/input.hpp"

using namespace stn;

TEST_CASE("input::places") {
  const std::string_view text = "ab\ncd\n\nx";
  CHECK(place_at(text, 0).line == 1);
  CHECK(place_at(text, 4).line == 2);
  CHECK(place_at(text, 4).column == 2);
  CHECK(place_at(text, 7).line == 4);
  PlaceCounter counter(text);
  CHECK(counter.at(1).column == 2);
  CHECK(counter.at(3).line == 2);
  CHECK(counter.at(7).column == 1);
  CHECK(byte_order_mark("\xEF\xBB\xBF{}") == 3);
  CHECK(byte_order_mark("{}") == 0);
}

TEST_CASE("input::PlaceCounter asked in any order agrees with place_at") {
  std::mt19937_64 rng(5);
  for (int round = 0; round < 200; ++round) {
    std::string text;
    for (int i = 0; i < 40; ++i) text += rng() % 4 == 0 ? '\n' : 'x';
    PlaceCounter counter(text);
    for (int ask = 0; ask < 30; ++ask) {
      const auto offset = static_cast<std::size_t>(rng() % (text.size() + 1));
      const auto got = counter.at(offset), expected = place_at(text, offset);
      CHECK(got.line == expected.line);
      CHECK(got.column == expected.column);
    }
  }
}

TEST_CASE("input::Input") {
  const auto held = Input::from_text("t", "text");
  CHECK(held.name() == "t");
  CHECK(held.text() == "text");
  CHECK_FALSE(held.page_release().active());
  char path[] = "/tmp/stn-input-XXXXXX";
  const int fd = mkstemp(path);
  REQUIRE(fd >= 0);
  close(fd);
  std::ofstream(path) << "mapped bytes";
  const auto mapped = Input::open(path);
  CHECK(mapped.name() == path);
  CHECK(mapped.text() == "mapped bytes");
  CHECK(mapped.mapped());
  // Kept without its pages, and read again from the descriptor even once the path is gone.
  const auto kept = mapped.kept();
  CHECK(kept.text().empty());
  std::remove(path);
  CHECK(kept.reread().text() == "mapped bytes");
  CHECK(kept.reread().name() == path);
  CHECK(held.kept().reread().text() == "text");
  CHECK_THROWS_AS((void)Input::open(path), Error);
}
