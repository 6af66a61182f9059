#include "core/spool.h"

#include <unistd.h>

#include <cerrno>
#include <stdexcept>

namespace jointsim::core {
namespace {

[[noreturn]] void Fail(const char* what) {
  throw std::runtime_error(std::string("cannot ") + what +
                           " the run's temporary spool file: " + std::strerror(errno));
}

}  // namespace

Spool::Spool(size_t buffer_bytes) : capacity_(buffer_bytes > 0 ? buffer_bytes : 1) {}

void Spool::Append(std::string_view bytes) {
  while (!bytes.empty()) {
    const size_t room = capacity_ - buffer_.size();
    const size_t n = bytes.size() < room ? bytes.size() : room;
    if (buffer_.capacity() < capacity_) buffer_.reserve(capacity_);
    buffer_.append(bytes.substr(0, n));
    bytes.remove_prefix(n);
    if (buffer_.size() == capacity_) Flush();
  }
}

void Spool::Flush() {
  if (buffer_.empty()) return;
  if (!file_) {
    file_.reset(std::tmpfile());
    if (!file_) Fail("create");
  }
  const int fd = fileno(file_.get());
  const char* data = buffer_.data();
  size_t left = buffer_.size();
  while (left > 0) {
    const ssize_t written = ::pwrite(fd, data, left, static_cast<off_t>(flushed_));
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) Fail("write");
    data += written;
    left -= static_cast<size_t>(written);
    flushed_ += static_cast<size_t>(written);
  }
  buffer_.clear();
}

void Spool::ForEachChunk(const std::function<void(std::string_view)>& sink) const {
  if (file_) {
    const int fd = fileno(file_.get());
    std::string chunk(capacity_, '\0');
    size_t offset = 0;
    while (offset < flushed_) {
      const size_t want = flushed_ - offset < capacity_ ? flushed_ - offset : capacity_;
      const ssize_t got = ::pread(fd, chunk.data(), want, static_cast<off_t>(offset));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) Fail("read");
      sink(std::string_view(chunk.data(), static_cast<size_t>(got)));
      offset += static_cast<size_t>(got);
    }
  }
  if (!buffer_.empty()) sink(buffer_);
}

void Spool::WriteTo(std::ostream& out) const {
  ForEachChunk([&out](std::string_view chunk) {
    out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
  });
}

}  // namespace jointsim::core
