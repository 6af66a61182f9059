#pragma once
// Append-only storage on disk for what a run accumulates tick after tick (trace rows, detection
// rows, per-tick samples), so a run's memory stays flat however long it is. The bytes live in
// an unnamed temporary file (std::tmpfile: the system removes it when it is closed or the
// process ends, kill -9 included, so nothing is ever left behind) made at the first flush; a
// short run never touches the disk. Standard library and POSIX only.

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace jointsim::core {

class Spool {
 public:
  /// buffer_bytes: how much is kept in memory before it goes to the file.
  explicit Spool(size_t buffer_bytes = size_t{1} << 16);

  /// Throws std::runtime_error when the temporary file cannot be made or written (disk full).
  void Append(std::string_view bytes);
  size_t size() const { return flushed_ + buffer_.size(); }
  bool empty() const { return size() == 0; }
  /// Calls sink with every byte appended so far, in order, in chunks; appending may go on after.
  void ForEachChunk(const std::function<void(std::string_view)>& sink) const;
  /// Writes every byte appended so far to out.
  void WriteTo(std::ostream& out) const;

 private:
  struct Close {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  void Flush();

  size_t capacity_;
  std::string buffer_;
  std::unique_ptr<std::FILE, Close> file_;
  size_t flushed_ = 0;  ///< bytes in the file
};

/// A std::vector-like series of trivially copyable values kept in a Spool.
template <class T>
requires std::is_trivially_copyable_v<T>
class SpooledVector {
 public:
  void push_back(const T& value) {
    spool_.Append({reinterpret_cast<const char*>(&value), sizeof value});
  }
  size_t size() const { return spool_.size() / sizeof(T); }
  bool empty() const { return spool_.empty(); }
  /// Every value pushed so far, in order (read back into memory: call once, at the end).
  std::vector<T> Load() const {
    std::vector<T> values(size());
    auto* out = reinterpret_cast<char*>(values.data());
    spool_.ForEachChunk([&out](std::string_view chunk) {
      std::memcpy(out, chunk.data(), chunk.size());
      out += chunk.size();
    });
    return values;
  }

 private:
  Spool spool_{size_t{1} << 14};
};

}  // namespace jointsim::core
