// The container of pipeflow's checkpoint files, shared by the 2D run's
// (checkpoint.hpp) and the 3D pipe's (pipe_checkpoint.hpp): a magic and a
// format version, then tagged sections, each  char[4] tag | u64 length |
// length bytes, and last "END " of length 8 holding the FNV-1a 64 of every byte
// before its tag; written atomically (temporary file, fsync, rename, folder
// fsync) and read once from the front with every length checked.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace pf::sim {

// Every refusal and every I/O failure of a checkpoint file; what() names the file and the reason.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// FNV-1a 64 (Fowler-Noll-Vo), the checksum of the format; also a convenient scene hash.
std::uint64_t fnv1a_64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL);
// 16 lower-case hex digits.
std::string hash_hex(std::uint64_t hash);

namespace checkpoint_io {

using Tag = std::array<char, 4>;
constexpr Tag kEndTag = {'E', 'N', 'D', ' '};
// The sections both formats have (their layouts differ; see each format's header).
constexpr Tag kMetaTag = {'M', 'E', 'T', 'A'};
constexpr Tag kApplicationTag = {'A', 'P', 'P', 'L'};
constexpr Tag kFluidTag = {'F', 'L', 'U', 'I'};
constexpr Tag kDriveTag = {'D', 'R', 'I', 'V'};

inline std::string tag_text(const Tag& tag) { return std::string(tag.data(), tag.size()); }
inline std::string errno_text(int error) { return std::strerror(error); }

// A section body under construction.
class ByteBuffer {
 public:
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  void put_vector(const Eigen::Vector2d& v) {
    put(v.x());
    put(v.y());
  }
  void put_vector(const Eigen::Vector3d& v) {
    for (int a = 0; a < 3; ++a) put(v[a]);
  }
  void put_string(std::string_view s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes_.append(s);
  }
  void put_doubles(const std::vector<double>& values) {
    put(static_cast<std::uint64_t>(values.size()));
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// A FILE* that hashes what it writes and turns every failure into a CheckpointError.
class HashingWriter {
 public:
  HashingWriter(const std::string& path, const std::string& tmp_path)
      : path_(path), tmp_(tmp_path) {
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_) fail("cannot create", errno);
  }
  ~HashingWriter() {
    if (file_) std::fclose(file_);
  }
  HashingWriter(const HashingWriter&) = delete;
  HashingWriter& operator=(const HashingWriter&) = delete;

  void write(const void* data, std::size_t size) {
    if (size == 0) return;
    hash_ = fnv1a_64(std::string_view(static_cast<const char*>(data), size), hash_);
    errno = 0;
    if (std::fwrite(data, 1, size, file_) != size) fail("cannot write", errno ? errno : EIO);
  }
  void section(const Tag& tag, const std::string& head, const void* tail = nullptr,
               std::size_t tail_bytes = 0) {
    write(tag.data(), tag.size());
    const std::uint64_t length = head.size() + tail_bytes;
    write(&length, sizeof length);
    write(head.data(), head.size());
    write(tail, tail_bytes);
  }
  std::uint64_t hash() const { return hash_; }

  // fflush + fsync + fclose, each checked: a full disk often shows only here.
  void close() {
    if (std::fflush(file_) != 0) fail("cannot write", errno);
    if (::fsync(::fileno(file_)) != 0) fail("cannot sync", errno);
    std::FILE* file = std::exchange(file_, nullptr);
    if (std::fclose(file) != 0) fail("cannot close", errno);
  }

  [[noreturn]] void fail(const char* what, int error) const {
    throw CheckpointError("cannot write checkpoint " + path_ + ": " + what + " " + tmp_ + ": " +
                          errno_text(error));
  }

 private:
  std::string path_;
  std::string tmp_;
  std::FILE* file_ = nullptr;
  std::uint64_t hash_ = fnv1a_64({});
};

// Bounds-checked reads from one section's bytes.
class Cursor {
 public:
  Cursor(std::string_view bytes, std::string context)
      : bytes_(bytes), context_(std::move(context)) {}

  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  Eigen::Vector2d get_vector() {
    const double x = get<double>();
    const double y = get<double>();
    return {x, y};
  }
  Eigen::Vector3d get_vector3() {
    Eigen::Vector3d v;
    for (int a = 0; a < 3; ++a) v[a] = get<double>();
    return v;
  }
  // A u64 element count, checked against the bytes left so that a corrupt count cannot ask
  // for a huge allocation.
  std::size_t get_count(std::size_t element_bytes) {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (bytes_.size() - offset_) / element_bytes)
      corrupt("a count of " + std::to_string(n) + " overruns the section");
    return static_cast<std::size_t>(n);
  }
  std::string get_string() {
    const std::size_t n = get_count(1);
    std::string s(bytes_.substr(offset_, n));
    offset_ += n;
    return s;
  }
  std::vector<double> get_doubles() {
    std::vector<double> values(get_count(sizeof(double)));
    if (!values.empty())  // memcpy's pointers must not be null, even for 0 bytes
      std::memcpy(values.data(), bytes_.data() + offset_, values.size() * sizeof(double));
    offset_ += values.size() * sizeof(double);
    return values;
  }
  void expect_end() const {
    if (offset_ != bytes_.size())
      corrupt(std::to_string(bytes_.size() - offset_) + " unexpected bytes at its end");
  }
  [[noreturn]] void corrupt(const std::string& why) const {
    throw CheckpointError(context_ + " is corrupt: " + why);
  }

 private:
  void need(std::size_t n) const {
    if (n > bytes_.size() - offset_) corrupt("it ends early");
  }
  std::string_view bytes_;
  std::string context_;
  std::size_t offset_ = 0;
};

// The file, read once from the front, hashing every byte; each read is checked against the
// file size first.
class HashingReader {
 public:
  explicit HashingReader(const std::string& path) : path_(path) {
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) throw CheckpointError("cannot open checkpoint " + path + ": " + errno_text(errno));
    struct stat info {};
    if (::fstat(::fileno(file_), &info) != 0) {
      const int error = errno;
      std::fclose(file_);
      throw CheckpointError("cannot read checkpoint " + path + ": " + errno_text(error));
    }
    if (!S_ISREG(info.st_mode)) {
      std::fclose(file_);
      throw CheckpointError("checkpoint " + path + " is not a regular file");
    }
    size_ = static_cast<std::uint64_t>(info.st_size);
  }
  ~HashingReader() { std::fclose(file_); }
  HashingReader(const HashingReader&) = delete;
  HashingReader& operator=(const HashingReader&) = delete;

  const std::string& path() const { return path_; }
  std::uint64_t remaining() const { return size_ - offset_; }
  std::uint64_t hash() const { return hash_; }

  void read(void* data, std::size_t size, const std::string& what) {
    if (size > remaining()) truncated(what);
    errno = 0;
    if (std::fread(data, 1, size, file_) != size) {
      if (std::ferror(file_))
        throw CheckpointError("cannot read checkpoint " + path_ + ": " +
                              errno_text(errno ? errno : EIO));
      truncated(what);
    }
    hash_ = fnv1a_64(std::string_view(static_cast<const char*>(data), size), hash_);
    offset_ += size;
  }
  template <typename T>
  T get(const std::string& what) {
    T value;
    read(&value, sizeof value, what);
    return value;
  }
  std::string read_string(std::size_t size, const std::string& what) {
    std::string s(size, '\0');
    read(s.data(), size, what);
    return s;
  }
  // Hashes and drops size bytes in chunks (for sections a meta read does not need).
  void skip(std::uint64_t size, const std::string& what) {
    std::array<char, 1 << 16> chunk;
    while (size > 0) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(size, chunk.size()));
      read(chunk.data(), n, what);
      size -= n;
    }
  }

  [[noreturn]] void truncated(const std::string& what) const {
    throw CheckpointError("checkpoint " + path_ + " is truncated (" + std::to_string(size_) +
                          " bytes; it ends inside " + what + ")");
  }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
  std::uint64_t hash_ = fnv1a_64({});
};


// Writes magic, version, what `sections` writes and the END checksum to
// path + ".tmp", flushes and fsyncs it, renames it over path and fsyncs the
// folder: a crash at any moment leaves either the previous file or the new one.
// Throws CheckpointError naming the file and the errno text; the temporary
// file is removed and a previous checkpoint is untouched.
void write_checkpoint_file(const std::string& path, const Tag& magic, std::uint32_t version,
                           const std::function<void(HashingWriter&)>& sections);

// Reads and checks magic and version, then hands every section to
// read_section(tag, length, in), which consumes exactly its length bytes, up to
// the END checksum, which is verified, with nothing after it. Refuses a
// repeated section. Returns the tags seen (END last).
std::vector<Tag> read_checkpoint_sections(
    HashingReader& in, const Tag& magic, std::uint32_t version,
    const std::function<void(const Tag&, std::uint64_t, HashingReader&)>& read_section);

// A section's bytes, or nothing when it is not wanted: with meta_only only META
// and APPL are, the others are hashed and skipped.
std::optional<std::string> section_bytes(HashingReader& in, const Tag& tag, std::uint64_t length,
                                         bool meta_only);

// Throws "section X is missing" for the first of `required` not in `seen`.
void require_sections(const std::string& path, const std::vector<Tag>& seen,
                      const std::vector<Tag>& required);

}  // namespace checkpoint_io
}  // namespace pf::sim
