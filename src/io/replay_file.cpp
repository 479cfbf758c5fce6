#include "io/replay_file.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_bytes.h"

namespace apex {

std::string chunk_type_text(uint32_t type) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((type >> (8 * i)) & 0xffu);
    s += (c >= 0x20 && c < 0x7f) ? c : '?';
  }
  return s;
}

uint32_t crc32_of(std::string_view bytes, uint32_t crc) {
  // zlib's crc32 takes a uInt length: feed it in pieces that fit.
  uLong c = crc;
  const auto* p = reinterpret_cast<const Bytef*>(bytes.data());
  size_t n = bytes.size();
  while (n > 0) {
    const uInt k = static_cast<uInt>(std::min<size_t>(n, 1u << 30));
    c = ::crc32(c, p, k);
    p += k, n -= k;
  }
  return static_cast<uint32_t>(c);
}

void ByteWriter::u32(uint32_t v) {
  for (int i = 0; i < 4; ++i) s_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void ByteWriter::u64(uint64_t v) {
  for (int i = 0; i < 8; ++i) s_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void ByteWriter::f64(double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  u64(bits);
}

void ByteWriter::str(std::string_view v) {
  u32(static_cast<uint32_t>(v.size()));
  s_.append(v);
}

std::string_view ByteReader::take(size_t n) {
  if (n > s_.size() - pos_)
    throw ReplayFormatError("payload ends " + std::to_string(n - (s_.size() - pos_)) + " bytes early");
  const std::string_view v = s_.substr(pos_, n);
  pos_ += n;
  return v;
}

uint8_t ByteReader::u8() { return static_cast<uint8_t>(take(1)[0]); }

uint32_t ByteReader::u32() {
  const std::string_view b = take(4);
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<unsigned char>(b[i])) << (8 * i);
  return v;
}

uint64_t ByteReader::u64() {
  const std::string_view b = take(8);
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(b[i])) << (8 * i);
  return v;
}

double ByteReader::f64() {
  const uint64_t bits = u64();
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

std::string ByteReader::str() {
  const uint32_t n = u32();
  return std::string(take(n));
}

uint32_t ByteReader::count(size_t min_bytes) {
  const uint32_t n = u32();
  if (min_bytes > 0 && n > (s_.size() - pos_) / min_bytes)
    throw ReplayFormatError("a count of " + std::to_string(n) + " items does not fit in the payload");
  return n;
}

namespace {


}  // namespace

ReplayWriter::ReplayWriter(const std::string& path) : path_(path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(Error{path, 0, "", std::string("cannot open for writing: ") + std::strerror(errno)});
  f_ = ::fdopen(fd, "wb");
  if (!f_) {
    ::close(fd);
    throw InputError(Error{path, 0, "", std::string("cannot open for writing: ") + std::strerror(errno)});
  }
  ByteWriter pre;
  pre.bytes().append(kReplayMagic, sizeof kReplayMagic);
  pre.u32(kReplayFormatVersion);
  pre.u32(0);  // flags, none yet
  if (!write_all(::fileno(f_), pre.bytes().data(), pre.bytes().size())) {
    const std::string why = std::strerror(errno);
    close();
    throw InputError(Error{path, 0, "", "cannot write it: " + why});
  }
  bytes_ = pre.bytes().size();
}

ReplayWriter::~ReplayWriter() { close(); }

void ReplayWriter::fail(const char* why) {
  error_ = path_ + ": write failed after " + std::to_string(chunks_) + " complete chunks: " + why;
}

void ReplayWriter::write_chunk(uint32_t type, std::string_view payload) {
  if (failed() || !f_) return;
  ByteWriter c;
  c.u32(type);
  c.u32(static_cast<uint32_t>(payload.size()));
  c.bytes().append(payload);
  c.u32(crc32_of(c.bytes()));
  // Straight to the file descriptor (no stdio buffer): once this returns the chunk is the operating system's,
  // and a crash of apex after it keeps it.
  if (!write_all(::fileno(f_), c.bytes().data(), c.bytes().size())) return fail(std::strerror(errno));
  bytes_ += c.bytes().size();
  ++chunks_;
}

void ReplayWriter::close() {
  if (!f_) return;
  if (::fclose(f_) != 0 && !failed()) fail(std::strerror(errno));
  f_ = nullptr;
}

ReplayScan scan_replay_bytes(std::string_view b, const std::string& name) {
  ReplayScan r;
  r.file_size = b.size();
  if (b.size() < kReplayPreambleBytes || std::memcmp(b.data(), kReplayMagic, sizeof kReplayMagic) != 0)
    throw InputError(Error{name, 0, "", "not an apex replay (no APEXRPLY magic at its start)"});
  ByteReader pre(b.substr(8, 8));
  r.version = pre.u32();
  if (r.version == 0 || r.version > kReplayFormatVersion)
    throw InputError(Error{name, 0, "", "replay format version " + std::to_string(r.version) +
                                            ", but this apex reads versions 1 to " +
                                            std::to_string(kReplayFormatVersion) + " (recorded by a newer apex?)"});
  size_t pos = kReplayPreambleBytes;
  while (pos < b.size()) {
    const auto cut = [&](const std::string& why) {
      r.cut_at = pos;
      r.cut_chunk = r.chunks.size();
      r.cut_reason = why;
    };
    const size_t left = b.size() - pos;
    if (left < kReplayChunkOverhead) {
      cut("the chunk's header is cut short (" + std::to_string(left) + " of at least 12 bytes)");
      break;
    }
    ByteReader head(b.substr(pos, 8));
    const uint32_t type = head.u32(), len = head.u32();
    if (len > kReplayMaxChunkBytes) {
      cut("implausible chunk length " + std::to_string(len));
      break;
    }
    if (len + kReplayChunkOverhead > left) {
      cut("the chunk is cut short (" + std::to_string(left) + " of " + std::to_string(len + kReplayChunkOverhead) +
          " bytes)");
      break;
    }
    const std::string_view body = b.substr(pos, 8 + len);
    const uint32_t crc = ByteReader(b.substr(pos + 8 + len, 4)).u32();
    if (crc32_of(body) != crc) {
      cut("CRC mismatch in chunk " + chunk_type_text(type) + " (damaged data)");
      break;
    }
    r.chunks.push_back(ReplayChunk{type, pos, std::string(body.substr(8))});
    pos += len + kReplayChunkOverhead;
  }
  return r;
}

ReplayScan scan_replay(const std::string& path) {
  std::string bytes, why;
  if (!read_file_bytes(path, bytes, &why)) throw InputError(Error{path, 0, "", "cannot read it: " + why});
  return scan_replay_bytes(bytes, path);
}

}  // namespace apex
