#pragma once
/// \file
/// The pieces every rogue binary file format shares (roadmaps, policy weights): little-endian
/// byte writing and bounds-checked reading, the FNV-1a checksum, and the atomic write (a temporary
/// file beside the target, then a rename over it, so a reader never sees half a file).

#include "rogue/base/cxx20.hpp"  // first: a build below C++20 stops with one clear message

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>

#include "rogue/base/fingerprint.hpp"

namespace rogue {

/// A file that cannot be written, or that is refused on loading (roadmaps, weights,
/// checkpoints derive from it). what() reads "<path>: <problem>".
class FileError : public std::runtime_error {
 public:
  FileError(const std::filesystem::path& path, const std::string& problem)
      : std::runtime_error(path.string() + ": " + problem), path_(path), problem_(problem) {}
  const std::filesystem::path& path() const { return path_; }
  /// The message without the path.
  const std::string& problem() const { return problem_; }

 private:
  std::filesystem::path path_;
  std::string problem_;
};

}  // namespace rogue

namespace rogue::detail {

inline std::uint64_t checksum_of(std::string_view data) {
  Fnv1a h;
  h.add_bytes(reinterpret_cast<const unsigned char*>(data.data()), data.size());
  return h.value();
}

/// The little-endian unsigned integer of sizeof(T) bytes at `p` (one load where the machine is
/// little-endian, as every machine rogue runs on is; byte by byte elsewhere): ByteReader's fields,
/// and the arrays of a large file read in place.
template <class T>
T load_le(const char* p) {
  if constexpr (std::endian::native == std::endian::little) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
  } else {
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      v |= static_cast<T>(static_cast<unsigned char>(p[i])) << (8 * i);
    return v;
  }
}

/// Writes v's sizeof(T) bytes at `p`, little-endian (load_le's inverse).
template <class T>
void store_le(char* p, T v) {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(p, &v, sizeof(T));
  } else {
    for (std::size_t i = 0; i < sizeof(T); ++i) p[i] = static_cast<char>((v >> (8 * i)) & 0xFF);
  }
}

class ByteWriter {
 public:
  void bytes(std::string_view s) { out_.append(s); }
  void u32(std::uint32_t v) { little_endian(v); }
  void u64(std::uint64_t v) { little_endian(v); }
  /// Room for `bytes` more without reallocation (a large image's edges are millions of fields).
  void reserve(std::size_t bytes) { out_.reserve(out_.size() + bytes); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void text(std::string_view s) {
    u64(s.size());
    bytes(s);
  }
  /// The header every rogue file starts with: 8-byte magic, u32 version, u32 `extra` (a
  /// format-specific field), u64 file size (filled by seal()). 24 bytes.
  void header(std::string_view magic, std::uint32_t version, std::uint32_t extra) {
    bytes(magic);
    u32(version);
    u32(extra);
    u64(0);
  }
  /// u64 entry count, then each key and value as text.
  void fingerprint(const Fingerprint& fp) {
    u64(fp.size());
    for (const auto& [k, v] : fp.entries()) {
      text(k);
      text(v);
    }
  }
  /// Writes the total size into the header and appends the checksum: the finished file image.
  std::string seal() {
    const std::uint64_t size = out_.size() + 8;
    for (std::size_t i = 0; i < 8; ++i)
      out_[size_offset + i] = static_cast<char>((size >> (8 * i)) & 0xFF);
    const std::uint64_t sum = checksum_of(out_);
    u64(sum);
    return std::move(out_);
  }
  static constexpr std::size_t size_offset = 16;  ///< where header() puts the file size

 private:
  template <class T>
  void little_endian(T v) {
    char b[sizeof(T)];
    store_le(b, v);
    out_.append(b, sizeof(T));  // one append, not a push_back per byte
  }
  std::string out_;
};

/// Reads little-endian values; a read past the end throws a "corrupt" message (the size and
/// checksum were right, so the content contradicts itself).
class ByteReader {
 public:
  ByteReader(std::string_view data, std::size_t pos) : data_(data), pos_(pos) {}
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  double f64() { return std::bit_cast<double>(le(8)); }
  /// What ByteWriter::fingerprint wrote; a key twice is corrupt.
  Fingerprint fingerprint() {
    const std::uint64_t count = u64();
    need_items(count, 16, "fingerprint entry");
    std::vector<Fingerprint::Entry> entries;
    entries.reserve(static_cast<std::size_t>(count));
    for (std::uint64_t i = 0; i < count; ++i) {
      std::string key = text("a fingerprint key");
      std::string value = text("a fingerprint value");
      entries.emplace_back(std::move(key), std::move(value));
    }
    try {
      return Fingerprint::from_entries(std::move(entries));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(std::string("corrupt: ") + e.what());
    }
  }
  std::string text(const char* what) {
    const std::uint64_t n = u64();
    need(n, what);
    std::string s(data_.substr(pos_, static_cast<std::size_t>(n)));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  /// Throws unless `count` items of `item_size` bytes fit before the end.
  void need_items(std::uint64_t count, std::size_t item_size, const char* what) const {
    if (count > (data_.size() - pos_) / item_size)
      throw std::runtime_error(std::string("corrupt: ") + what + " count " + std::to_string(count) +
                               " does not fit in the file");
  }
  std::size_t position() const { return pos_; }
  /// Skips `count` items of `item_size` bytes (checked like need_items); returns where they start.
  std::size_t skip_items(std::uint64_t count, std::size_t item_size, const char* what) {
    need_items(count, item_size, what);
    const std::size_t start = pos_;
    pos_ += static_cast<std::size_t>(count) * item_size;
    return start;
  }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > data_.size() - pos_)
      throw std::runtime_error(std::string("corrupt: ") + what + " runs past the end of the data");
  }
  std::uint64_t le(int n) {
    need(static_cast<std::uint64_t>(n), "a field");
    const char* p = data_.data() + pos_;
    pos_ += static_cast<std::size_t>(n);
    return n == 4 ? load_le<std::uint32_t>(p) : load_le<std::uint64_t>(p);
  }
  std::string_view data_;
  std::size_t pos_;
};

inline std::uint64_t read_le64(std::string_view data, std::size_t pos) {
  return load_le<std::uint64_t>(data.data() + pos);
}

/// A name beside `path` that no other writer (thread or process) picks at the same time.
inline std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  static std::atomic<std::uint64_t> counter{0};
  Fnv1a h;
  h.add_u64(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  h.add_u64(
      static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
  h.add_u64(counter++);
  std::filesystem::path tmp = path;
  tmp += ".tmp-" + h.hex().substr(2);
  return tmp;
}

/// The part of a file image before its trailing 8-byte checksum, after checking the total size
/// in its header (ByteWriter::header) but not the checksum. Throws std::runtime_error:
/// "truncated: file ends after N bytes, expected M", "corrupt: file has N bytes, expected M
/// (...)", "corrupt: the header declares an impossible size ...". Requires data.size() >=
/// header_size.
inline std::string_view sized_body(std::string_view data, std::size_t header_size) {
  constexpr std::size_t checksum_size = 8;
  const std::size_t size = data.size();
  const std::uint64_t declared = read_le64(data, ByteWriter::size_offset);
  if (size < declared)
    throw std::runtime_error("truncated: file ends after " + std::to_string(size) +
                             " bytes, expected " + std::to_string(declared));
  if (size > declared)
    throw std::runtime_error("corrupt: file has " + std::to_string(size) + " bytes, expected " +
                             std::to_string(declared) + " (trailing data, or a damaged header)");
  if (declared < header_size + checksum_size)
    throw std::runtime_error("corrupt: the header declares an impossible size of " +
                             std::to_string(declared) + " bytes");
  return data.substr(0, size - checksum_size);
}

/// Checks the trailing checksum of an image whose size sized_body accepted (FNV-1a of everything
/// before it); throws std::runtime_error "corrupt: checksum mismatch (stored ..., computed ...)".
inline void verify_checksum(std::string_view data) {
  constexpr std::size_t checksum_size = 8;
  const std::uint64_t stored = read_le64(data, data.size() - checksum_size);
  const std::uint64_t computed = checksum_of(data.substr(0, data.size() - checksum_size));
  if (stored != computed)
    throw std::runtime_error("corrupt: checksum mismatch (stored " + format_hex(stored) +
                             ", computed " + format_hex(computed) + ")");
}

/// sized_body, then verify_checksum: the body of a whole, intact image.
inline std::string_view verified_body(std::string_view data, std::size_t header_size) {
  const std::string_view body = sized_body(data, header_size);
  verify_checksum(data);
  return body;
}

/// Writes `image` to `path` through a temporary file beside it and a rename over it. Throws
/// std::runtime_error saying what failed; the target is then left as it was. (rename is atomic on
/// POSIX within a file system; the data is not fsync'ed, so a power cut may still lose it.)
inline void write_file_atomically(const std::filesystem::path& path, std::string_view image) {
  const std::filesystem::path tmp = temporary_path_for(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create the temporary file " + tmp.string());
    out.write(image.data(), static_cast<std::streamsize>(image.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("writing the temporary file " + tmp.string() + " failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot rename " + tmp.string() + " over it: " + ec.message());
  }
}

/// The bytes of the file at `path`; throws std::runtime_error ("no such file", "is a directory,
/// not a <kind> file", ...) when it cannot be read.
inline std::string read_whole_file(const std::filesystem::path& path, std::string_view kind) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("no such file");
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error("is a directory, not a " + std::string(kind) + " file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot be opened for reading");
  // One read of the whole file (a character iterator was a tenth of a small query's time).
  std::string data;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size < data.max_size()) {
    data.resize(static_cast<std::size_t>(size));
    in.read(data.data(), static_cast<std::streamsize>(size));
    data.resize(static_cast<std::size_t>(in.gcount()));  // a file that shrank meanwhile
  }
  if (!in.eof()) {  // the size was not known, or the file grew: read what is left
    char buffer[65536];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
      data.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw std::runtime_error("read error");
  return data;
}

/// A whole file's bytes in a buffer that is not zero-filled first (a std::string is: for a file
/// of 100 MB that cost as much as reading it).
struct FileBytes {
  std::unique_ptr<char[]> bytes;
  std::size_t size = 0;
  std::string_view view() const { return {bytes.get(), size}; }
};

/// read_whole_file into FileBytes: the same checks and messages.
inline FileBytes read_file_bytes(const std::filesystem::path& path, std::string_view kind) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || std::filesystem::is_directory(path, ec) || size == 0) {
    std::string s = read_whole_file(path, kind);  // its checks and messages, or an empty file
    FileBytes f{std::unique_ptr<char[]>(new char[std::max<std::size_t>(s.size(), 1)]), s.size()};
    std::memcpy(f.bytes.get(), s.data(), s.size());
    return f;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot be opened for reading");
  FileBytes f{std::unique_ptr<char[]>(new char[static_cast<std::size_t>(size)]),
              static_cast<std::size_t>(size)};
  in.read(f.bytes.get(), static_cast<std::streamsize>(size));
  f.size = static_cast<std::size_t>(in.gcount());  // a file that shrank meanwhile
  if (in.bad()) throw std::runtime_error("read error");
  if (f.size == size && in.peek() != std::char_traits<char>::eof()) {
    // The file grew while it was read: read it again, whole.
    std::string s = read_whole_file(path, kind);
    f = FileBytes{std::unique_ptr<char[]>(new char[s.size()]), s.size()};
    std::memcpy(f.bytes.get(), s.data(), s.size());
  }
  return f;
}

}  // namespace rogue::detail
