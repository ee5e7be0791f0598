#include "stn/input.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace stn {

namespace {

struct FileCloser {
  int fd;
  ~FileCloser() { ::close(fd); }
};

std::string read_all(int fd, const std::string& name) {
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const auto got = ::read(fd, buffer, sizeof buffer);
    if (got == 0) return text;
    if (got < 0) {
      if (errno == EINTR) continue;
      throw Error(std::string("cannot read: ") + std::strerror(errno), {}, name);
    }
    text.append(buffer, static_cast<std::size_t>(got));
  }
}

}  // namespace

Input Input::from_text(std::string name, std::string text) {
  Input input;
  input.name_ = std::move(name);
  auto owned = std::make_shared<const std::string>(std::move(text));
  input.text_ = *owned;
  input.storage_ = std::move(owned);
  return input;
}

Input Input::open(const std::string& path) {
  if (path.empty() || path == "-") return from_text("<stdin>", read_all(STDIN_FILENO, "<stdin>"));
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(std::string("cannot open: ") + std::strerror(errno), {}, path);
  FileCloser closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0)
    throw Error(std::string("cannot stat: ") + std::strerror(errno), {}, path);
  if (S_ISDIR(info.st_mode)) throw Error("is a directory", {}, path);
  if (!S_ISREG(info.st_mode) || info.st_size == 0) return from_text(path, read_all(fd, path));
  const auto size = static_cast<std::size_t>(info.st_size);
  // Small files are faulted in at once (faster); large ones page in on demand as clean,
  // file-backed pages that the kernel can drop again: reading costs page cache, not heap.
  constexpr std::size_t kPopulateLimit = std::size_t{1} << 30;
  const int flags = MAP_PRIVATE | (size <= kPopulateLimit ? MAP_POPULATE : 0);
  void* mapped = ::mmap(nullptr, size, PROT_READ, flags, fd, 0);
  if (mapped == MAP_FAILED) return from_text(path, read_all(fd, path));
  ::madvise(mapped, size, MADV_SEQUENTIAL);
  Input input;
  input.name_ = path;
  input.text_ = std::string_view(static_cast<const char*>(mapped), size);
  input.storage_ = std::shared_ptr<const void>(
      mapped, [size](const void* p) { ::munmap(const_cast<void*>(p), size); });
  return input;
}

Place place_at(std::string_view text, std::size_t offset) {
  return PlaceCounter(text).at(offset);
}

Place PlaceCounter::at(std::size_t offset) {
  offset = std::min(offset, text_.size());
  if (offset < counted_) *this = PlaceCounter(text_);
  for (auto newline = text_.find('\n', counted_); newline < offset;
       newline = text_.find('\n', newline + 1)) {
    ++line_;
    line_start_ = newline + 1;
  }
  counted_ = offset;
  return {line_, offset - line_start_ + 1};
}

}  // namespace stn
