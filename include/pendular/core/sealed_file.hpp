// pendular/core/sealed_file.hpp -- the one binary container of the library's files.
//
// Host-side only (POSIX: open, fsync, rename; throws). Used by the capillary table
// file (force/capillary/tabulated.hpp) and the DEM checkpoint (dem/io.hpp).
//
// Layout (native byte order, 32-byte header, then the payload):
//   offset  0  char[8]  magic, one per file kind ("PENDTAB\0", "PNDLRCKP")
//   offset  8  u32      format version of that kind
//   offset 12  u32      byte-order mark 0x0A0B0C0D (a file from a machine of the
//                       other byte order is refused, not misread)
//   offset 16  u64      payload size in bytes
//   offset 24  u64      FNV-1a 64 checksum of bytes 0..23 and of the payload
//   offset 32  payload
// FNV-1a detects every single-byte change: each step h -> (h ^ b) * P is a
// bijection of h, so two inputs differing in one byte keep differing states.
//
// write_sealed(path, kind, payload): atomic. The bytes go to path.tmp.<pid> in the
//   same directory, which is fflush'ed and fsync'ed, renamed over path (POSIX
//   rename is atomic) and the directory is fsync'ed. Any failure removes the
//   temporary and throws parse_error(path, 0, reason); path is then untouched (the
//   previous file, if any, is intact).
// read_sealed(path, kind): the payload, after every check, in this order: the
//   file opens, is at least a header long, magic, version, byte order, payload
//   size = file size - 32 (else "truncated" / "trailing bytes"), checksum. Each
//   failure is a parse_error naming the file and what failed; nothing of the
//   payload is returned before all checks pass. Readers never write.
// payload_writer / payload_reader: trivially copyable values and vectors of them
//   (a vector is a u64 count then the elements); the reader checks every count
//   against the bytes left before allocating ("payload truncated at byte N").
// cache_dir(why_not): ${XDG_CACHE_HOME:-$HOME/.cache}/pendular (a relative
//   XDG_CACHE_HOME is ignored), created if missing: where the tools and examples keep
//   files they build once (capillary tables); nullopt, and why in why_not, when there
//   is no such place.
#pragma once

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "error.hpp"

namespace pendular::sealed {

struct file_kind {
  char magic[8];
  std::uint32_t version;
  const char* name;  // for messages: "capillary table", "checkpoint"
};

inline constexpr std::size_t header_size = 32;
inline constexpr std::uint32_t byte_order_mark = 0x0A0B0C0Du;

inline constexpr std::uint64_t fnv1a64(const unsigned char* p, std::size_t n,
                                       std::uint64_t h = 0xcbf29ce484222325ull) noexcept {  // offset basis 14695981039346656037
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

namespace detail {
inline std::string errno_text(int e) { return std::string(std::strerror(e)); }

// (resize + memcpy: GCC 12 at -O3 warns falsely (-Wstringop-overflow) on a vector
// insert of a few bytes)
template <class V>
void put(std::vector<unsigned char>& b, const V& v) {
  const std::size_t n = b.size();
  b.resize(n + sizeof(V));
  std::memcpy(b.data() + n, &v, sizeof(V));
}
template <class V>
V get(const unsigned char* p) {
  V v;
  std::memcpy(&v, p, sizeof(V));
  return v;
}
inline std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}
inline std::vector<unsigned char> make_header(const file_kind& k, const unsigned char* payload, std::size_t n) {
  std::vector<unsigned char> h(k.magic, k.magic + 8);
  put(h, k.version);
  put(h, byte_order_mark);
  put(h, static_cast<std::uint64_t>(n));
  const std::uint64_t sum = fnv1a64(payload, n, fnv1a64(h.data(), h.size()));
  put(h, sum);
  return h;
}
}  // namespace detail

inline void write_sealed(const std::string& path, const file_kind& kind, const std::vector<unsigned char>& payload) {
  const std::vector<unsigned char> head = detail::make_header(kind, payload.data(), payload.size());
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  std::FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) throw parse_error(path, 0, "cannot write: cannot create " + tmp + ": " + detail::errno_text(errno));
  auto fail = [&](const std::string& what, int e) {
    if (fp) std::fclose(fp);
    std::remove(tmp.c_str());
    throw parse_error(path, 0, "cannot write: " + what + (e ? ": " + detail::errno_text(e) : std::string()) +
                                   " (the previous file, if any, is unchanged)");
  };
  if (std::fwrite(head.data(), 1, head.size(), fp) != head.size()) fail("write failed", errno);
  if (!payload.empty() && std::fwrite(payload.data(), 1, payload.size(), fp) != payload.size())
    fail("write failed", errno);
  if (std::fflush(fp) != 0) fail("flush failed", errno);
  if (::fsync(::fileno(fp)) != 0) fail("fsync failed", errno);
  const int rc = std::fclose(fp);
  fp = nullptr;
  if (rc != 0) fail("close failed", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename of " + tmp + " failed", errno);
  // Make the rename durable. Some file systems cannot sync a directory (EINVAL).
  const int dfd = ::open(detail::directory_of(path).c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    const int r = ::fsync(dfd);
    const int e = errno;
    ::close(dfd);
    if (r != 0 && e != EINVAL && e != ENOTSUP)
      throw parse_error(path, 0, "written, but fsync of its directory failed: " + detail::errno_text(e));
  }
}

inline std::vector<unsigned char> read_sealed(const std::string& path, const file_kind& kind) {
  std::FILE* fp = std::fopen(path.c_str(), "rb");
  if (!fp) throw parse_error(path, 0, std::string("cannot open for reading: ") + detail::errno_text(errno));
  std::vector<unsigned char> b;
  unsigned char chunk[65536];
  std::size_t got;
  while ((got = std::fread(chunk, 1, sizeof chunk, fp)) > 0) b.insert(b.end(), chunk, chunk + got);
  const bool err = std::ferror(fp) != 0;
  std::fclose(fp);
  if (err) throw parse_error(path, 0, "read error");
  const std::string what = std::string("not a pendular ") + kind.name + " file";
  if (b.size() < 8 || std::memcmp(b.data(), kind.magic, 8) != 0)
    throw parse_error(path, 0, what + " (bad magic" + (b.size() < 8 ? ": shorter than the magic)" : ")"));
  if (b.size() < header_size)
    throw parse_error(path, 0, "truncated " + std::string(kind.name) + " file: " + std::to_string(b.size()) +
                                   " bytes, shorter than the " + std::to_string(header_size) + "-byte header");
  const auto version = detail::get<std::uint32_t>(b.data() + 8);
  if (version != kind.version)
    throw parse_error(path, 0, std::string(kind.name) + " format version " + std::to_string(version) +
                                   ", this build reads version " + std::to_string(kind.version));
  if (detail::get<std::uint32_t>(b.data() + 12) != byte_order_mark)
    throw parse_error(path, 0, "bad byte-order mark (written on a machine of another byte order, or corrupted)");
  const auto size = detail::get<std::uint64_t>(b.data() + 16);
  const std::uint64_t have = b.size() - header_size;
  if (size > have)
    throw parse_error(path, 0, "truncated " + std::string(kind.name) + " file: header announces " +
                                   std::to_string(size) + " payload bytes, the file holds " + std::to_string(have));
  if (size < have)
    throw parse_error(path, 0, std::to_string(have - size) + " trailing bytes after the " + std::to_string(size) +
                                   "-byte payload (corrupted)");
  const std::uint64_t sum = fnv1a64(b.data() + header_size, static_cast<std::size_t>(size), fnv1a64(b.data(), 24));
  if (detail::get<std::uint64_t>(b.data() + 24) != sum)
    throw parse_error(path, 0, "checksum mismatch (corrupted " + std::string(kind.name) + " file)");
  return std::vector<unsigned char>(b.begin() + static_cast<std::ptrdiff_t>(header_size), b.end());
}

// ---- payload encoding ----
struct payload_writer {
  std::vector<unsigned char> bytes;
  template <class V>
  void pod(const V& v) {
    static_assert(std::is_trivially_copyable_v<V>);
    detail::put(bytes, v);
  }
  template <class V>
  void vec(const std::vector<V>& v) {
    static_assert(std::is_trivially_copyable_v<V>);
    pod(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) {
      const auto* p = reinterpret_cast<const unsigned char*>(v.data());
      bytes.insert(bytes.end(), p, p + v.size() * sizeof(V));
    }
  }
};

class payload_reader {
 public:
  payload_reader(const std::vector<unsigned char>& b, std::string source) : b_(b), src_(std::move(source)) {}
  template <class V>
  void pod(V& v) {
    static_assert(std::is_trivially_copyable_v<V>);
    need(sizeof(V), "a value");
    std::memcpy(&v, b_.data() + at_, sizeof(V));
    at_ += sizeof(V);
  }
  template <class V>
  V pod() {
    V v;
    pod(v);
    return v;
  }
  template <class V>
  void vec(std::vector<V>& v, const char* what = "an array") {
    static_assert(std::is_trivially_copyable_v<V>);
    std::uint64_t n = 0;
    pod(n);
    if (n > (b_.size() - at_) / sizeof(V))
      fail(std::string(what) + " of " + std::to_string(n) + " elements does not fit in the " +
           std::to_string(b_.size() - at_) + " bytes left");
    v.resize(static_cast<std::size_t>(n));
    if (n) std::memcpy(v.data(), b_.data() + at_, static_cast<std::size_t>(n) * sizeof(V));
    at_ += static_cast<std::size_t>(n) * sizeof(V);
  }
  std::size_t offset() const noexcept { return at_; }
  std::size_t left() const noexcept { return b_.size() - at_; }
  // Throws unless every byte was read.
  void finish() const {
    if (at_ != b_.size()) fail(std::to_string(b_.size() - at_) + " unread bytes at the end of the payload");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw parse_error(src_, 0, "payload byte " + std::to_string(at_) + ": " + why);
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (n > b_.size() - at_) fail(std::string("payload truncated: ") + what + " needs " + std::to_string(n) + " bytes, " +
                                  std::to_string(b_.size() - at_) + " left");
  }
  const std::vector<unsigned char>& b_;
  std::string src_;
  std::size_t at_ = 0;
};

inline std::optional<std::filesystem::path> cache_dir(std::string& why_not) {
  namespace fs = std::filesystem;
  fs::path base;
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) base = xdg;
  else if (home && *home) base = fs::path(home) / ".cache";
  else {
    why_not = "neither XDG_CACHE_HOME nor HOME is set";
    return std::nullopt;
  }
  const fs::path dir = base / "pendular";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) {
    why_not = "cannot create " + dir.string() + ": " + (ec ? ec.message() : std::string("not a directory"));
    return std::nullopt;
  }
  return dir;
}

}  // namespace pendular::sealed
