#include "asekit/io/detail/mat_support.hpp"

#include <mutex>

#include "asekit/core/error.hpp"

namespace ase::detail {

// matio reports problems through a log function that prints by default; the library never
// prints, so the last message is kept for the exception text instead.
namespace {
void keep_matio_message(int, char* message) { matio_message() = message ? message : ""; }
}  // namespace

std::string& matio_message() {
  thread_local std::string message;
  return message;
}
void silence_matio() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("asekit", keep_matio_message); });
}

void verify_written_mat(const std::string& tmp, const std::string& target, size_t variables) {
  const std::string what = target + ": cannot write (the written file is incomplete: disk full?)";
  try {
    check_mat_structure(tmp);
  } catch (const InputError&) {
    throw InputError(what);
  }
  mat_t* mat = Mat_Open(tmp.c_str(), MAT_ACC_RDONLY);
  if (!mat) throw InputError(what);
  size_t n = 0;
  while (matvar_t* info = Mat_VarReadNextInfo(mat)) {
    ++n;
    Mat_VarFree(info);
  }
  Mat_Close(mat);
  if (n != variables) throw InputError(what);
}

// ------------------------------------------------------------------------------------------
// Text: .mat char arrays are UTF-16 code units; asekit strings are UTF-8.
// ------------------------------------------------------------------------------------------
std::u16string utf8_to_utf16(const std::string& s) {
  std::u16string out;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    char32_t cp = c;
    size_t len = 1;
    if (c >= 0xF0) {
      len = 4;
      cp = c & 0x07;
    } else if (c >= 0xE0) {
      len = 3;
      cp = c & 0x0F;
    } else if (c >= 0xC0) {
      len = 2;
      cp = c & 0x1F;
    }
    if (i + len > s.size()) {  // malformed tail: keep the byte
      len = 1;
      cp = c;
    }
    for (size_t k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    if (cp >= 0x10000) {
      cp -= 0x10000;
      out += static_cast<char16_t>(0xD800 + (cp >> 10));
      out += static_cast<char16_t>(0xDC00 + (cp & 0x3FF));
    } else {
      out += static_cast<char16_t>(cp);
    }
    i += len;
  }
  return out;
}

}  // namespace ase::detail
