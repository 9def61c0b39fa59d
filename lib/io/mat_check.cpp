// Structural check of a level-5 MAT file before matio reads it (mat_support.hpp).
//
// matio trusts the tags of a file: a char array whose dimensions exceed its data is read past
// the end of its buffer, a data element of 0 bytes leaves the matrix uninitialized, a huge
// struct field-name length or a dimensions element of another integer type crash it. This walk
// checks every uncompressed element against the bytes actually present, and every declared
// size against core/limits.hpp, before matio allocates anything. Compressed elements are left
// to matio (their sizes are checked from Mat_VarReadNextInfo by the reader).
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "asekit/core/error.hpp"
#include "asekit/core/limits.hpp"
#include "asekit/io/detail/mat_support.hpp"

namespace ase::detail {

namespace {

// MAT-file data types (MATLAB "MAT-File Format", Table 1-1) and array classes (Table 1-3).
enum : std::uint32_t {
  miINT8 = 1,
  miUINT8 = 2,
  miINT16 = 3,
  miUINT16 = 4,
  miINT32 = 5,
  miUINT32 = 6,
  miSINGLE = 7,
  miDOUBLE = 9,
  miINT64 = 12,
  miUINT64 = 13,
  miMATRIX = 14,
  miCOMPRESSED = 15,
  miUTF8 = 16,
  miUTF16 = 17,
  miUTF32 = 18
};
enum : std::uint32_t {
  mxCELL = 1,
  mxSTRUCT = 2,
  mxOBJECT = 3,
  mxCHAR = 4,
  mxSPARSE = 5,
  mxDOUBLE = 6,
  mxUINT64 = 15,
  mxFUNCTION = 16
};

std::int64_t type_bytes(std::uint32_t type) {
  switch (type) {
    case miINT8:
    case miUINT8:
    case miUTF8:
      return 1;
    case miINT16:
    case miUINT16:
    case miUTF16:
      return 2;
    case miINT32:
    case miUINT32:
    case miSINGLE:
    case miUTF32:
      return 4;
    case miDOUBLE:
    case miINT64:
    case miUINT64:
      return 8;
    default:
      return 0;
  }
}

constexpr int max_depth = 32;

class Checker {
 public:
  Checker(std::string path, std::vector<unsigned char> bytes, bool swap)
      : path_(std::move(path)), b_(std::move(bytes)), swap_(swap) {}

  void run() {
    std::int64_t pos = 128;
    const std::int64_t end = static_cast<std::int64_t>(b_.size());
    while (pos + 8 <= end) {
      Tag t = tag(pos, end, "top-level element");
      if (t.type == miMATRIX)
        matrix(t, 0, "variable at byte " + std::to_string(pos));
      else if (t.type != miCOMPRESSED)
        fail(pos, "element of type " + std::to_string(t.type) +
                      ", expected a matrix (14) or a "
                      "compressed element (15)");
      pos = t.next;
    }
  }

 private:
  struct Tag {
    std::uint32_t type;
    std::int64_t data, bytes, next;  // data start, data bytes, start of the next element
  };

  [[noreturn]] void fail(std::int64_t at, const std::string& what) const {
    throw InputError(path_ + ": byte " + std::to_string(at) + ": " + what +
                     " (file damaged or truncated)");
  }

  std::uint32_t u32(std::int64_t at) const {
    std::uint32_t v;
    std::memcpy(&v, b_.data() + at, 4);
    return swap_ ? __builtin_bswap32(v) : v;
  }

  /// The tag at `pos` (normal or small data element); its data must lie before `end`.
  Tag tag(std::int64_t pos, std::int64_t end, const std::string& what) const {
    if (pos + 8 > end) fail(pos, what + ": no room for its 8-byte tag");
    const std::uint32_t w = u32(pos);
    Tag t{};
    if (w >> 16) {  // small data element: type and size in one word, data in the next 4 bytes
      t.type = w & 0xffff;
      t.bytes = w >> 16;
      t.data = pos + 4;
      if (t.bytes > 4) fail(pos, what + ": small element of " + std::to_string(t.bytes) + " bytes");
      t.next = pos + 8;
      return t;
    }
    t.type = w;
    t.bytes = u32(pos + 4);
    t.data = pos + 8;
    if (t.bytes > end - t.data)
      fail(pos, what + " declares " + std::to_string(t.bytes) + " bytes, only " +
                    std::to_string(end - t.data) + " present");
    const std::int64_t padded = t.type == miCOMPRESSED ? t.bytes : (t.bytes + 7) / 8 * 8;
    t.next = std::min(t.data + padded, end);
    return t;
  }

  /// A numeric or text data element holding at least `count` items.
  void data(const Tag& t, std::int64_t count, std::int64_t at, const std::string& what) const {
    const std::int64_t size = type_bytes(t.type);
    if (size == 0) fail(at, what + ": data type " + std::to_string(t.type) + " is not numeric");
    if (t.bytes % size != 0 || t.bytes / size < count)
      fail(at, what + ": " + std::to_string(t.bytes) + " bytes of data for " +
                   std::to_string(count) + " entries of " + std::to_string(size) + " bytes");
  }

  // `count` matrices one after another from `pos` (the elements of a cell array, the field
  // values of a struct array), each checked as a matrix of its own; `what` names the kind.
  void nested_matrices(std::int64_t pos, std::int64_t end, std::int64_t count,
                       const std::string& what, int depth) {
    for (std::int64_t i = 0; i < count; ++i) {
      const std::string w = what + " " + std::to_string(i + 1);
      const Tag c = tag(pos, end, w);
      if (c.type != miMATRIX) fail(pos, w + " is not a matrix");
      matrix(c, depth + 1, w);
      pos = c.next;
    }
  }

  void matrix(const Tag& m, int depth, const std::string& what) {
    if (depth > max_depth) fail(m.data, what + ": nested deeper than " + std::to_string(max_depth));
    const std::int64_t end = m.data + m.bytes;
    if (m.bytes == 0) return;  // an empty cell or struct field
    const Tag flags = tag(m.data, end, what + ": array flags");
    if (flags.type != miUINT32 || flags.bytes != 8)
      fail(m.data, what + ": array flags of type " + std::to_string(flags.type) + " and " +
                       std::to_string(flags.bytes) + " bytes, expected 8 bytes of type 6");
    const std::uint32_t word = u32(flags.data);
    const std::uint32_t cls = word & 0xff;
    const bool complex = word & 0x800;
    if (cls < mxCELL || cls > mxFUNCTION)
      fail(flags.data, what + ": array class " + std::to_string(cls) + ", expected 1 to 16");
    const Tag dims = tag(flags.next, end, what + ": dimensions");
    if (dims.type != miINT32 || dims.bytes < 8 || dims.bytes % 4 != 0)
      fail(flags.next, what + ": dimensions of type " + std::to_string(dims.type) + " and " +
                           std::to_string(dims.bytes) +
                           " bytes, expected two or more 32-bit integers (type 5)");
    const Tag name = tag(dims.next, end, what + ": name");
    if (name.type != miINT8) fail(dims.next, what + ": name of type " + std::to_string(name.type));
    std::string at = what;
    if (depth == 0 && name.bytes > 0 && name.bytes <= 63) {  // a top-level variable: its name
      at = "variable '";
      for (std::int64_t k = 0; k < name.bytes; ++k) {
        const char c = static_cast<char>(b_[static_cast<size_t>(name.data + k)]);
        at += c >= 32 && c < 127 ? c : '?';
      }
      at += "'";
    }
    const std::int64_t rank = dims.bytes / 4;
    if (rank > 32) fail(flags.next, what + ": " + std::to_string(rank) + " dimensions");
    std::int64_t numel = 1;
    for (std::int64_t k = 0; k < rank; ++k) {
      const auto d = static_cast<std::int32_t>(u32(dims.data + 4 * k));
      if (d < 0)
        fail(dims.data, at + ": dimension " + std::to_string(k + 1) + " is " + std::to_string(d));
      check_size(SizeLimit::matrix_dimension, d,
                 path_ + ": " + at + ": dimension " + std::to_string(k + 1));
      numel = d == 0 ? 0 : (numel > INT64_MAX / d ? INT64_MAX : numel * d);
    }
    std::int64_t pos = name.next;
    switch (cls) {
      case mxCELL:
        nested_matrices(pos, end, numel, at + ": cell", depth);
        return;
      case mxSTRUCT: {
        const Tag len = tag(pos, end, at + ": field-name length");
        if (len.type != miINT32 || len.bytes != 4)
          fail(pos, at + ": field-name length of type " + std::to_string(len.type));
        const auto l = static_cast<std::int32_t>(u32(len.data));
        if (l < 1 || l > 4096)
          fail(len.data, at + ": field-name length " + std::to_string(l) + ", expected 1 to 4096");
        const Tag names = tag(len.next, end, at + ": field names");
        if (names.type != miINT8 || names.bytes % l != 0)
          fail(len.next, at + ": " + std::to_string(names.bytes) +
                             " bytes of field names, not a multiple of the length " +
                             std::to_string(l));
        const std::int64_t nfields = names.bytes / l;
        for (std::int64_t f = 0; f < nfields; ++f)
          if (std::memchr(b_.data() + names.data + f * l, 0, static_cast<size_t>(l)) == nullptr)
            fail(names.data + f * l, at + ": field name " + std::to_string(f + 1) +
                                         " is not terminated within its " + std::to_string(l) +
                                         " bytes");
        pos = names.next;
        const std::int64_t count =
            nfields == 0 ? 0 : (numel > INT64_MAX / nfields ? INT64_MAX : numel * nfields);
        nested_matrices(pos, end, count, at + ": field value", depth);
        return;
      }
      case mxOBJECT:
      case mxFUNCTION:
        return;  // matio does not read these into numbers; the reader refuses their class
      case mxSPARSE:
        return;  // refused by the reader ("use full()") from the info, before its data is read
      default: {
        // Numeric or char: real part, then the imaginary part of a complex array.
        const Tag re = tag(pos, end, at + ": data");
        data(re, numel, pos, at + ": data");
        if (cls == mxCHAR && re.type != miUINT16 && re.type != miUTF16 && re.type != miUINT8 &&
            re.type != miUTF8 && re.type != miINT8)
          fail(pos, at + ": text of data type " + std::to_string(re.type));
        if (complex && cls != mxCHAR) {
          const Tag im = tag(re.next, end, at + ": imaginary data");
          data(im, numel, re.next, at + ": imaginary data");
        }
        (void)mxDOUBLE;
        (void)mxUINT64;
        return;
      }
    }
  }

  std::string path_;
  std::vector<unsigned char> b_;
  bool swap_;
};

}  // namespace

void check_mat_structure(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // matio reports the file that cannot be opened
  in.seekg(0, std::ios::end);
  const std::int64_t size = in.tellg();
  if (size < 128) return;  // not level 5 (level 4, or not a MAT file): matio decides
  check_memory(size, path + ": the whole file");
  in.seekg(0);
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), size);
  if (!in) return;
  const bool level5 =
      (bytes[124] == 0x00 && bytes[125] == 0x01 && bytes[126] == 'I' && bytes[127] == 'M') ||
      (bytes[124] == 0x01 && bytes[125] == 0x00 && bytes[126] == 'M' && bytes[127] == 'I');
  if (!level5) return;
  // "IM" read as a little-endian 16-bit word is 0x4D49: the file was written little-endian.
  const bool file_little = bytes[126] == 'I';
  const bool host_little = std::endian::native == std::endian::little;
  Checker(path, std::move(bytes), file_little != host_little).run();
}

}  // namespace ase::detail
