#include "core/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"

#ifndef SEDRANS_VERSION
#define SEDRANS_VERSION "unknown"
#endif

namespace sedrans::core {

static_assert(std::endian::native == std::endian::little,
              "checkpoint files are little-endian raw memory (checkpoint.hpp); add byte swapping for this host");

namespace {
constexpr std::size_t magic_len = sizeof(checkpoint_magic) - 1;
constexpr std::size_t max_version_len = 64;

std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = c & 1u ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[n] = c;
  }
  return t;
}

std::string hex(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "0x%016llx", static_cast<unsigned long long>(v));
  return b;
}

template <class T>
void append(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}
}  // namespace

std::uint32_t crc32(const void* data, std::size_t n) {
  static const auto table = make_crc_table();
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) { h ^= c; h *= 0x100000001b3ULL; }
  return h;
}

const char* program_version() { return SEDRANS_VERSION; }

// ---- writer -----------------------------------------------------------------

void CheckpointWriter::begin_section(std::string_view tag) {
  if (section_at_ != std::string::npos) throw std::logic_error("checkpoint writer: nested section " + std::string(tag));
  payload_.push_back(static_cast<char>(tag.size()));
  payload_.append(tag);
  section_at_ = payload_.size();
  append<std::uint64_t>(payload_, 0);
}

void CheckpointWriter::end_section() {
  const std::uint64_t len = payload_.size() - section_at_ - sizeof(std::uint64_t);
  std::memcpy(payload_.data() + section_at_, &len, sizeof len);
  section_at_ = std::string::npos;
}

void CheckpointWriter::item_header(std::string_view name, char type, std::uint32_t size, std::uint64_t count) {
  payload_.push_back(static_cast<char>(name.size()));
  payload_.append(name);
  payload_.push_back(type);
  append(payload_, size);
  append(payload_, count);
}

std::string CheckpointWriter::finish(std::uint64_t scene_hash) const {
  if (section_at_ != std::string::npos) throw std::logic_error("checkpoint writer: section left open");
  std::string out(checkpoint_magic, magic_len);
  append(out, checkpoint_format_version);
  append(out, scene_hash);
  const std::string v = program_version();
  append(out, static_cast<std::uint32_t>(v.size()));
  out += v;
  append(out, static_cast<std::uint64_t>(payload_.size()));
  append(out, crc32(payload_.data(), payload_.size()));
  out += payload_;
  return out;
}

// ---- reader -----------------------------------------------------------------

void CheckpointReader::fail_at(const std::string& what, std::size_t at) const {
  throw InputError("checkpoint " + name_ + ": " + what + " at byte " + std::to_string(at));
}
void CheckpointReader::fail(const std::string& what) const { fail_at(what, pos_); }

void CheckpointReader::need(std::uint64_t n, const char* what) const {
  const std::size_t end = section_.empty() ? payload_end_ : section_end_;
  if (n > end - pos_)
    fail(std::string("truncated: ") + what + " needs " + std::to_string(n) + " bytes, " + std::to_string(end - pos_) +
         " left" + (section_.empty() ? "" : " in section '" + section_ + "'"));
}

template <class T>
T CheckpointReader::raw(const char* what) {
  need(sizeof(T), what);
  T v;
  std::memcpy(&v, bytes_.data() + pos_, sizeof v);
  pos_ += sizeof v;
  return v;
}

CheckpointReader::CheckpointReader(std::string bytes, std::string name, const CheckpointExpect& ex)
    : bytes_(std::move(bytes)), name_(std::move(name)) {
  payload_end_ = bytes_.size();  // until the header is read, bounds are the file
  if (bytes_.size() < magic_len || bytes_.compare(0, magic_len, checkpoint_magic) != 0) {
    if (bytes_.empty()) fail("empty file (not a sedrans checkpoint)");
    fail_at("bad magic (not a sedrans checkpoint: the file does not start with \"SEDRANS-CKPT\")", 0);
  }
  pos_ = magic_len;
  const auto fmt = raw<std::uint32_t>("format version");
  if (fmt != checkpoint_format_version)
    fail_at("format version " + std::to_string(fmt) + ", this program reads version " +
                std::to_string(checkpoint_format_version),
            magic_len);
  const std::size_t hash_at = pos_;
  scene_hash_ = raw<std::uint64_t>("scene hash");
  const auto vlen = raw<std::uint32_t>("program version length");
  if (vlen > max_version_len) fail("program version length " + std::to_string(vlen) + " (at most 64): garbled header");
  need(vlen, "program version");
  version_ = bytes_.substr(pos_, vlen);
  pos_ += vlen;
  if (ex.check_version && version_ != program_version())
    fail("written by sedrans " + version_ + ", this is sedrans " + program_version() +
         " (a resumed run is bit-identical only with the program that wrote the checkpoint)");
  const auto plen = raw<std::uint64_t>("payload length");
  const auto crc = raw<std::uint32_t>("checksum");
  const std::size_t start = pos_;
  if (plen > bytes_.size() - start)
    fail("truncated: header says " + std::to_string(plen) + " payload bytes, the file holds " +
         std::to_string(bytes_.size() - start));
  if (plen < bytes_.size() - start)
    fail_at(std::to_string(bytes_.size() - start - plen) + " unexpected bytes after the payload", start + plen);
  if (ex.verify_checksum) {
    const auto got = crc32(bytes_.data() + start, plen);
    if (got != crc)
      fail("payload checksum mismatch (stored CRC-32 " + hex(crc).replace(2, 8, "") + ", computed " + hex(got).replace(2, 8, "") +
           "): the file is corrupt");
  }
  if (ex.check_scene && scene_hash_ != ex.scene_hash)
    fail_at("foreign checkpoint: written for a different scene (scene hash " + hex(scene_hash_) + ", the scene to resume hashes to " +
                hex(ex.scene_hash) + ")",
            hash_at);
  payload_end_ = start + plen;
}

CheckpointReader CheckpointReader::from_file(const std::filesystem::path& path, const CheckpointExpect& expect) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("checkpoint " + path.string() + ": cannot open (missing or unreadable)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError("checkpoint " + path.string() + ": not a regular file");
  std::string bytes;
  // Read in blocks up to the limit: a longer file is refused after
  // max_bytes + 1 bytes, whatever its claimed size.
  const std::uint64_t limit = expect.max_bytes > 0 ? expect.max_bytes : ~std::uint64_t{0};
  char block[1 << 16];
  while (in && bytes.size() <= limit) {
    const std::uint64_t want = std::min<std::uint64_t>(sizeof block, limit - bytes.size() + 1);
    in.read(block, static_cast<std::streamsize>(want));
    bytes.append(block, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError("checkpoint " + path.string() + ": read error");
  if (bytes.size() > limit)
    throw InputError("checkpoint " + path.string() + ": larger than the " + std::to_string(limit) +
                     " bytes a checkpoint of this scene can need (not a checkpoint of this run)");
  return CheckpointReader(std::move(bytes), path.string(), expect);
}

void CheckpointReader::begin_section(std::string_view tag) {
  if (!section_.empty()) fail("section '" + section_ + "' still open");
  const std::size_t at = pos_;
  const auto n = raw<std::uint8_t>("section tag length");
  need(n, "section tag");
  const std::string got = bytes_.substr(pos_, n);
  pos_ += n;
  if (got != tag) fail_at("expected section '" + std::string(tag) + "', found '" + got + "'", at);
  const auto len = raw<std::uint64_t>("section length");
  need(len, "section body");
  section_ = got;
  section_end_ = pos_ + len;
}

void CheckpointReader::end_section() {
  if (pos_ != section_end_)
    fail(std::to_string(section_end_ - pos_) + " unread bytes at the end of section '" + section_ + "'");
  section_.clear();
}

void CheckpointReader::expect_end() {
  if (!section_.empty()) fail("section '" + section_ + "' not closed");
  if (pos_ != payload_end_) fail(std::to_string(payload_end_ - pos_) + " unexpected bytes after the last section");
}

std::uint64_t CheckpointReader::read_item_header(std::string_view name, char type, std::uint32_t size,
                                                 std::uint64_t n) {
  if (section_.empty()) fail("field '" + std::string(name) + "' read outside a section");
  const std::size_t at = pos_;
  const auto nl = raw<std::uint8_t>("field name length");
  need(nl, "field name");
  const std::string got = bytes_.substr(pos_, nl);
  pos_ += nl;
  const std::string where = " in section '" + section_ + "'";
  if (got != name) fail_at("expected field '" + std::string(name) + "', found '" + got + "'" + where, at);
  const auto t = raw<char>("field type");
  const auto sz = raw<std::uint32_t>("field element size");
  if (t != type || sz != size)
    fail_at("field '" + got + "'" + where + " has type '" + std::string(1, t) + "' of " + std::to_string(sz) +
                " bytes, expected '" + std::string(1, type) + "' of " + std::to_string(size),
            at);
  const std::size_t count_at = pos_;
  const auto count = raw<std::uint64_t>("field element count");
  if (n != any && count != n)
    fail_at("field '" + got + "'" + where + " has " + std::to_string(count) + " elements, expected " + std::to_string(n),
            count_at);
  if (count > (section_end_ - pos_) / size)
    fail("truncated: field '" + got + "'" + where + " claims " + std::to_string(count) + " elements of " +
         std::to_string(size) + " bytes, " + std::to_string(section_end_ - pos_) + " bytes left");
  return count;
}

void CheckpointReader::read_array(std::string_view name, char type, std::uint32_t size, std::uint64_t lo,
                                  std::uint64_t, void* out) {
  const auto count = read_item_header(name, type, size, lo);
  std::memcpy(out, bytes_.data() + pos_, count * size);
  pos_ += count * size;
}

std::string CheckpointReader::get_string(std::string_view name) {
  const auto count = read_item_header(name, 'c', 1, any);
  std::string s = bytes_.substr(pos_, count);
  pos_ += count;
  return s;
}

}  // namespace sedrans::core
