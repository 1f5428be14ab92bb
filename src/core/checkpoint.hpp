#pragma once
// Checkpoint files: a binary container for the state of a run (issue 6,
// "Robust runs"), written by CheckpointWriter and read back by
// CheckpointReader. What goes into it is decided by the owners of the state
// (dem::System::save, coupling::CoupledSolver::save, ...); this file only
// knows bytes, names and types.
//
// Layout (all integers little-endian; doubles as IEEE-754 binary64 bytes):
//   offset 0   12 B  magic "SEDRANS-CKPT"
//          12  u32   format version (checkpoint_format_version)
//          16  u64   scene hash: FNV-1a 64 of the canonical resolved scene
//                    (refuses a checkpoint from another scene: "foreign")
//          24  u32   length n of the program version, then n bytes
//              u64   payload length P
//              u32   CRC-32 (IEEE 802.3) of the P payload bytes
//              P B   payload: sections
//   section = u8 tag length, tag, u64 body length, body (items)
//   item    = u8 name length, name, u8 type code, u32 element size,
//             u64 element count, count * size bytes
// Why binary and raw: a bit-identical resume needs every double exactly
// (text would need 17-digit round trips of ~10^6 numbers), and the hot
// arrays (positions, motions, loads) are trivially copyable records that
// are written as they lie in memory. Raw memory order makes the format
// little-endian; the static_assert in checkpoint.cpp refuses to build it on
// a big-endian host rather than write files no other machine reads.
// Why names and types per item: a truncated or garbled file is refused with
// the section, the field and the byte offset instead of being misread.
// Every count is checked against the bytes left before anything is
// allocated, so a corrupt length cannot make the reader allocate more than
// the file size.
//
// Errors: every problem is an InputError (exit 2, "bad input") of the form
//   "checkpoint PATH: WHAT at byte N".
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace sedrans::core {

inline constexpr char checkpoint_magic[] = "SEDRANS-CKPT";  // 12 bytes, no terminator in the file
inline constexpr std::uint32_t checkpoint_format_version = 5;  // 2: per-grain neighbour skins; 3: shooting slope of the column; 4: dem load[] holds torque / radius, mot[] r w and r^2 / I; 5: the inner neighbour level and its schedule

// CRC-32 (reflected polynomial 0xEDB88320, as zlib/PNG) and FNV-1a 64.
std::uint32_t crc32(const void* data, std::size_t n);
std::uint64_t fnv1a64(std::string_view s);
// The program version written into (and expected in) a checkpoint.
const char* program_version();

// Type codes of the items ('d' double, 'q' int64, 'Q' uint64, 'I' uint32,
// 'B' uint8, 'c' char, 'S' a trivially copyable record).
template <class T>
constexpr char type_code() {
  if constexpr (std::is_same_v<T, double>) return 'd';
  else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, long> || std::is_same_v<T, long long>) return 'q';
  else if constexpr (std::is_same_v<T, std::uint64_t> || std::is_same_v<T, unsigned long>) return 'Q';
  else if constexpr (std::is_same_v<T, std::uint32_t>) return 'I';
  else if constexpr (std::is_same_v<T, std::uint8_t>) return 'B';
  else if constexpr (std::is_same_v<T, char>) return 'c';
  else return 'S';
}

class CheckpointWriter {
 public:
  void begin_section(std::string_view tag);
  void end_section();

  template <class T>
  void put(std::string_view name, const T& v) { put_array(name, &v, 1); }
  template <class T>
  void put(std::string_view name, const std::vector<T>& v) { put_array(name, v.data(), v.size()); }
  void put(std::string_view name, const std::string& s) { put_array(name, s.data(), s.size()); }
  void put(std::string_view name, bool b) { const std::uint8_t u = b ? 1 : 0; put_array(name, &u, 1); }

  // Header + payload, ready for write_file_atomic.
  std::string finish(std::uint64_t scene_hash) const;

 private:
  template <class T>
  void put_array(std::string_view name, const T* p, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    item_header(name, type_code<T>(), sizeof(T), n);
    raw(p, n * sizeof(T));
  }
  void item_header(std::string_view name, char type, std::uint32_t size, std::uint64_t count);
  void raw(const void* p, std::size_t n) { payload_.append(static_cast<const char*>(p), n); }
  std::string payload_;
  std::size_t section_at_ = std::string::npos;  // offset of the open section's length field
};

struct CheckpointExpect {
  std::uint64_t scene_hash = 0;
  bool check_scene = true;
  bool check_version = true;
  bool verify_checksum = true;  // false only for the fuzz target (reaches the decoders)
  // from_file reads at most this many bytes and refuses a longer file (a
  // file larger than the scene's state can be, or a link to /dev/zero, is
  // refused without reading it whole); 0: no limit.
  std::uint64_t max_bytes = 0;
};

class CheckpointReader {
 public:
  // Parses and checks the header (magic, format version, program version,
  // scene hash, payload length, checksum); throws InputError naming `name`.
  CheckpointReader(std::string bytes, std::string name, const CheckpointExpect& expect);
  static CheckpointReader from_file(const std::filesystem::path& path, const CheckpointExpect& expect);

  const std::string& name() const { return name_; }
  std::uint64_t scene_hash() const { return scene_hash_; }
  const std::string& version() const { return version_; }

  void begin_section(std::string_view tag);
  void end_section();  // the section must be consumed exactly
  void expect_end();   // no bytes after the last section

  template <class T>
  T get(std::string_view name) {
    T v;
    read_array(name, type_code<T>(), sizeof(T), 1, 1, &v);
    return v;
  }
  bool get_flag(std::string_view name) {
    const auto u = get<std::uint8_t>(name);
    if (u > 1) fail("field '" + std::string(name) + "' is not a boolean (" + std::to_string(u) + ")");
    return u == 1;
  }
  std::string get_string(std::string_view name);
  // A vector of any length (bounded by the bytes left), or of exactly `n`.
  template <class T>
  std::vector<T> get_vector(std::string_view name, std::uint64_t n = any) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::uint64_t count = read_item_header(name, type_code<T>(), sizeof(T), n);
    std::vector<T> v(static_cast<std::size_t>(count));
    if (count) std::memcpy(static_cast<void*>(v.data()), bytes_.data() + pos_, count * sizeof(T));
    pos_ += count * sizeof(T);
    return v;
  }

  std::size_t offset() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const;  // "... at byte <current offset>"
  [[noreturn]] void fail_at(const std::string& what, std::size_t at) const;

  static constexpr std::uint64_t any = ~std::uint64_t{0};

 private:
  std::uint64_t read_item_header(std::string_view name, char type, std::uint32_t size, std::uint64_t n);
  void read_array(std::string_view name, char type, std::uint32_t size, std::uint64_t lo, std::uint64_t hi, void* out);
  template <class T>
  T raw(const char* what);
  void need(std::uint64_t n, const char* what) const;

  std::string bytes_, name_, version_;
  std::uint64_t scene_hash_ = 0;
  std::size_t pos_ = 0, payload_end_ = 0, section_end_ = 0;
  std::string section_;
};

}  // namespace sedrans::core
