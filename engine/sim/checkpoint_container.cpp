// The checkpoint container (see checkpoint_container.hpp).
#include "engine/sim/checkpoint_container.hpp"

#include <fcntl.h>

#include <bit>
#include <limits>

namespace pf::sim {

// Values are stored as their in-memory bytes; the format is defined as little-endian.
static_assert(std::endian::native == std::endian::little,
              "checkpoints store native bytes: add byte swapping for a big-endian host");
static_assert(sizeof(double) == 8 && std::numeric_limits<double>::is_iec559);

std::uint64_t fnv1a_64(std::string_view bytes, std::uint64_t hash) {
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kPrime;
  }
  return hash;
}

std::string hash_hex(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

namespace checkpoint_io {

namespace {

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

void write_checkpoint_file(const std::string& path, const Tag& magic, std::uint32_t version,
                           const std::function<void(HashingWriter&)>& sections) {
  const std::string tmp = path + ".tmp";
  try {
    HashingWriter out(path, tmp);
    out.write(magic.data(), magic.size());
    out.write(&version, sizeof version);
    sections(out);
    ByteBuffer end;
    end.put(out.hash());
    out.section(kEndTag, end.bytes());
    out.close();
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
      throw CheckpointError("cannot write checkpoint " + path + ": cannot rename " + tmp +
                            " to it: " + errno_text(errno));
    }
  } catch (const CheckpointError&) {
    std::remove(tmp.c_str());  // never leave a partial file; the old checkpoint is untouched
    throw;
  }
  // The rename is durable only once the folder is synced. EINVAL: the file system cannot sync
  // a folder (nothing more to do).
  const std::string folder = folder_of(path);
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) {
    throw CheckpointError("checkpoint " + path + " written, but its folder " + folder +
                          " cannot be opened to sync it: " + errno_text(errno));
  }
  const int synced = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (synced != 0 && error != EINVAL) {
    throw CheckpointError("checkpoint " + path + " written, but its folder " + folder +
                          " cannot be synced: " + errno_text(error));
  }
}

std::vector<Tag> read_checkpoint_sections(
    HashingReader& in, const Tag& magic, std::uint32_t version,
    const std::function<void(const Tag&, std::uint64_t, HashingReader&)>& read_section) {
  const std::string& path = in.path();
  Tag found{};
  in.read(found.data(), found.size(), "the header");
  if (found != magic) {
    throw CheckpointError("checkpoint " + path + " is not a pipeflow checkpoint (it does not start with \"" +
                          tag_text(magic) + "\")");
  }
  const auto found_version = in.get<std::uint32_t>("the header");
  if (found_version != version) {
    throw CheckpointError("checkpoint " + path + " has format version " +
                          std::to_string(found_version) + ", this pipeflow reads version " +
                          std::to_string(version));
  }
  std::vector<Tag> seen;
  while (true) {
    const std::uint64_t hash_before_tag = in.hash();
    Tag tag{};
    in.read(tag.data(), tag.size(), "a section header (the END checksum is missing)");
    const std::string name = "section " + tag_text(tag);
    const auto length = in.get<std::uint64_t>(name);
    if (length > in.remaining()) in.truncated(name);
    const std::string context = "checkpoint " + path + " " + name;
    if (std::find(seen.begin(), seen.end(), tag) != seen.end())
      throw CheckpointError(context + " is corrupt: the section repeats");
    seen.push_back(tag);
    if (tag != kEndTag) {
      read_section(tag, length, in);
      continue;
    }
    if (length != sizeof(std::uint64_t))
      throw CheckpointError(context + " is corrupt: a checksum of " + std::to_string(length) +
                            " bytes");
    const auto stored = in.get<std::uint64_t>(name);
    if (stored != hash_before_tag) {
      throw CheckpointError("checkpoint " + path + " is corrupt: checksum " + hash_hex(stored) +
                            " stored, " + hash_hex(hash_before_tag) + " computed");
    }
    if (in.remaining() != 0) {
      throw CheckpointError("checkpoint " + path + " is corrupt: " +
                            std::to_string(in.remaining()) + " bytes after the checksum");
    }
    return seen;
  }
}

std::optional<std::string> section_bytes(HashingReader& in, const Tag& tag, std::uint64_t length,
                                         bool meta_only) {
  const std::string name = "section " + tag_text(tag);
  if (meta_only && tag != kMetaTag && tag != kApplicationTag) {
    in.skip(length, name);
    return std::nullopt;
  }
  return in.read_string(static_cast<std::size_t>(length), name);
}

void require_sections(const std::string& path, const std::vector<Tag>& seen,
                      const std::vector<Tag>& required) {
  for (const Tag& tag : required) {
    if (std::find(seen.begin(), seen.end(), tag) == seen.end())
      throw CheckpointError("checkpoint " + path + " is corrupt: section " + tag_text(tag) +
                            " is missing");
  }
}

}  // namespace checkpoint_io
}  // namespace pf::sim
