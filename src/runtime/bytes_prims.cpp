// bytes_prims.cpp — byte strings: construction, access, and conversion to and from UTF-8 strings.
#include <cstring>

#include "data/numbers.hpp"
#include "data/port.hpp"
#include "print/printer.hpp"

namespace ergo {

namespace {

bool is_bytes(Value v) { return is_type(v, Type::Bytes); }
size_t bytes_length(Value b) { return as_generic(b)->nraw; }
unsigned char* bytes_data(Value b) { return as_generic(b)->raw(); }

void check_bytes(Interp& I, const char* who, Value v) {
  if (!is_bytes(v)) throw_wrong_type(I, who, "bytes?", v);
}

bool byte_value(Value v, unsigned char* out) {
  int64_t k;
  if (!num::to_int64(v, &k) || k < 0 || k > 255) return false;
  *out = static_cast<unsigned char>(k);
  return true;
}

Value make_bytes_from(Interp& I, const void* data, size_t n) {
  Value b = I.make_bytes(n);
  if (n) std::memcpy(bytes_data(b), data, n);
  return b;
}

Value p_bytes_p(Interp&, Value* a, int) { return Value::boolean(is_bytes(a[0])); }

Value p_make_bytes(Interp& I, Value* a, int n) {
  int64_t k;
  if (!num::to_int64(a[0], &k) || k < 0) throw_wrong_type(I, "make-bytes", "exact-nonnegative-integer?", a[0]);
  unsigned char fill = 0;
  if (n > 1 && !byte_value(a[1], &fill)) throw_wrong_type(I, "make-bytes", "byte?", a[1]);
  Value b = I.make_bytes(size_t(k));
  std::memset(bytes_data(b), fill, size_t(k));
  return b;
}

Value p_bytes(Interp& I, Value* a, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    unsigned char c;
    if (!byte_value(a[i], &c)) throw_wrong_type(I, "bytes", "byte?", a[i]);
    s.push_back(char(c));
  }
  return make_bytes_from(I, s.data(), s.size());
}

Value p_bytes_length(Interp& I, Value* a, int) {
  check_bytes(I, "bytes-length", a[0]);
  return Value::fixnum(int64_t(bytes_length(a[0])));
}

Value p_bytes_ref(Interp& I, Value* a, int n) {
  check_bytes(I, "bytes-ref", a[0]);
  int64_t k;
  if (!num::to_int64(a[1], &k) || k < 0) throw_wrong_type_at(I, "bytes-ref", "exact-nonnegative-integer?", 1, a, n);
  if (size_t(k) >= bytes_length(a[0])) throw_index_range(I, "bytes-ref", "byte string", a[1], bytes_length(a[0]), a[0]);
  return Value::fixnum(bytes_data(a[0])[k]);
}

Value p_bytes_set(Interp& I, Value* a, int n) {
  check_bytes(I, "bytes-set!", a[0]);
  int64_t k;
  if (!num::to_int64(a[1], &k) || k < 0) throw_wrong_type_at(I, "bytes-set!", "exact-nonnegative-integer?", 1, a, n);
  if (size_t(k) >= bytes_length(a[0])) throw_index_range(I, "bytes-set!", "byte string", a[1], bytes_length(a[0]), a[0]);
  unsigned char c;
  if (!byte_value(a[2], &c)) throw_wrong_type_at(I, "bytes-set!", "byte?", 2, a, n);
  bytes_data(a[0])[k] = c;
  return kVoid;
}

// The optional [start end] arguments a[k], a[k+1] of who over b.
void byte_range(Interp& I, const char* who, Value b, Value* a, int n, int k, size_t* start, size_t* end) {
  size_t len = bytes_length(b);
  int64_t s = 0, e = int64_t(len);
  if (n > k && (!num::to_int64(a[k], &s) || s < 0)) throw_wrong_type(I, who, "exact-nonnegative-integer?", a[k]);
  if (n > k + 1 && (!num::to_int64(a[k + 1], &e) || e < 0))
    throw_wrong_type(I, who, "exact-nonnegative-integer?", a[k + 1]);
  if (size_t(s) > len || size_t(e) > len || e < s)
    throw_contract(I, who, "index is out of range\n  starting index: " + std::to_string(s) +
                               "\n  ending index: " + std::to_string(e) + "\n  valid range: [0, " +
                               std::to_string(len) + "]");
  *start = size_t(s);
  *end = size_t(e);
}

Value p_subbytes(Interp& I, Value* a, int n) {
  check_bytes(I, "subbytes", a[0]);
  size_t s, e;
  byte_range(I, "subbytes", a[0], a, n, 1, &s, &e);
  return make_bytes_from(I, bytes_data(a[0]) + s, e - s);
}

Value p_bytes_append(Interp& I, Value* a, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    check_bytes(I, "bytes-append", a[i]);
    s.append(reinterpret_cast<const char*>(bytes_data(a[i])), bytes_length(a[i]));
  }
  return make_bytes_from(I, s.data(), s.size());
}

Value p_bytes_copy(Interp& I, Value* a, int) {
  check_bytes(I, "bytes-copy", a[0]);
  return make_bytes_from(I, bytes_data(a[0]), bytes_length(a[0]));
}

Value p_bytes_to_list(Interp& I, Value* a, int) {
  check_bytes(I, "bytes->list", a[0]);
  Value l = kNull;
  for (size_t i = bytes_length(a[0]); i-- > 0;) l = I.heap.cons(Value::fixnum(bytes_data(a[0])[i]), l);
  return l;
}

Value p_list_to_bytes(Interp& I, Value* a, int) {
  std::string s;
  Value l = a[0];
  for (; is_pair(l); l = cdr(l)) {
    unsigned char c;
    if (!byte_value(car(l), &c)) throw_wrong_type(I, "list->bytes", "(listof byte?)", a[0]);
    s.push_back(char(c));
  }
  if (!l.is_null()) throw_wrong_type(I, "list->bytes", "(listof byte?)", a[0]);
  return make_bytes_from(I, s.data(), s.size());
}

Value p_bytes_eq(Interp& I, Value* a, int n) {
  for (int i = 0; i < n; ++i) check_bytes(I, "bytes=?", a[i]);
  for (int i = 0; i + 1 < n; ++i) {
    if (bytes_length(a[i]) != bytes_length(a[i + 1]) ||
        std::memcmp(bytes_data(a[i]), bytes_data(a[i + 1]), bytes_length(a[i])) != 0)
      return kFalse;
  }
  return kTrue;
}

// (bytes->string/utf-8 b [err-char start end]): a byte that does not start a
// well-formed sequence (utf8_decode) raises, or becomes err-char when given.
Value p_bytes_to_string_utf8(Interp& I, Value* a, int n) {
  const char* who = "bytes->string/utf-8";
  check_bytes(I, who, a[0]);
  if (n > 1 && !a[1].is_char() && !a[1].is_false()) throw_wrong_type(I, who, "(or/c char? #f)", a[1]);
  size_t start, end;
  byte_range(I, who, a[0], a, n, 2, &start, &end);
  std::string_view text(reinterpret_cast<const char*>(bytes_data(a[0])) + start, end - start);
  bool well_formed;
  std::u32string s = utf8_decode(text, n > 1 && a[1].is_char() ? a[1].as_char() : 0xfffd, &well_formed);
  if (!well_formed && !(n > 1 && a[1].is_char())) {
    Value part = make_bytes_from(I, text.data(), text.size());
    throw_contract(I, who, "byte string is not a well-formed UTF-8 encoding\n  byte string: " +
                               print_to_string(I, part, PrintStyle::Write));
  }
  return I.make_string(std::u32string_view(s));
}

Value p_string_to_bytes_utf8(Interp& I, Value* a, int) {
  if (!is_string(a[0])) throw_wrong_type(I, "string->bytes/utf-8", "string?", a[0]);
  std::string s = utf8_encode(std::u32string_view(string_data(a[0]), string_length(a[0])));
  return make_bytes_from(I, s.data(), s.size());
}

Value p_string_utf8_length(Interp& I, Value* a, int) {
  if (!is_string(a[0])) throw_wrong_type(I, "string-utf-8-length", "string?", a[0]);
  size_t n = 0;
  for (size_t i = 0; i < string_length(a[0]); ++i) {
    char32_t c = string_data(a[0])[i];
    n += c < 0x80 ? 1 : c < 0x800 ? 2 : c < 0x10000 ? 3 : 4;
  }
  return Value::fixnum(int64_t(n));
}

const PrimDef kBytesPrims[] = {
    {"bytes?", p_bytes_p, 1, 1},
    {"make-bytes", p_make_bytes, 1, 2},
    {"bytes", p_bytes, 0, -1},
    {"bytes-length", p_bytes_length, 1, 1},
    {"bytes-ref", p_bytes_ref, 2, 2},
    {"bytes-set!", p_bytes_set, 3, 3},
    {"subbytes", p_subbytes, 2, 3},
    {"bytes-append", p_bytes_append, 0, -1},
    {"bytes-copy", p_bytes_copy, 1, 1},
    {"bytes->list", p_bytes_to_list, 1, 1},
    {"list->bytes", p_list_to_bytes, 1, 1},
    {"bytes=?", p_bytes_eq, 1, -1},
    {"bytes->string/utf-8", p_bytes_to_string_utf8, 1, 4},
    {"string->bytes/utf-8", p_string_to_bytes_utf8, 1, 4},
    {"string-utf-8-length", p_string_utf8_length, 1, 1},
};

}  // namespace

void register_bytes_primitives(Interp& I) { I.define_primitives(kBytesPrims); }

}  // namespace ergo
