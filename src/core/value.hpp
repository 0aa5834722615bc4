// value.hpp — the tagged 64-bit Value word: fixnums, immediates, heap pointers.
#pragma once

#include <cstdint>
#include <cstddef>

namespace ergo {

struct Object;

// Representation of a Value (low bits of the 64-bit word):
//
//   ....xxx1   fixnum: a 63-bit signed integer, the word shifted right by one
//   ....x000   pointer to a heap Object (8-byte aligned, never null for a
//              valid value; the all-zero word is the "empty" slot the
//              collector skips)
//   ....0010   immediate constant; bits 4..7 give its kind, bits 8..39 the
//              payload (a character's code point)
//
// A Value is trivially copyable; the collector finds Values on the C++ stack
// conservatively, so C++ code may hold them in locals freely. Values stored in
// C++ heap memory must live in a GC object or a RootedValues (see heap.hpp).
class Value {
 public:
  enum class Imm : uint8_t { False, True, Null, Void, Eof, Undefined, Unsupplied, Char };

  constexpr Value() : bits_(0) {}
  static constexpr Value from_bits(uint64_t b) { Value v; v.bits_ = b; return v; }
  constexpr uint64_t bits() const { return bits_; }

  // --- fixnums ---
  static constexpr int64_t kFixMax = (int64_t(1) << 61) - 1;  // keep headroom so +,- of two fit in int64
  static constexpr int64_t kFixMin = -(int64_t(1) << 61);
  static constexpr bool fits_fixnum(int64_t n) { return n >= kFixMin && n <= kFixMax; }
  static constexpr Value fixnum(int64_t n) { return from_bits((uint64_t(n) << 1) | 1); }
  constexpr bool is_fixnum() const { return bits_ & 1; }
  constexpr int64_t as_fixnum() const { return int64_t(bits_) >> 1; }

  // --- heap pointers ---
  static Value object(const Object* p) { return from_bits(reinterpret_cast<uint64_t>(p)); }
  constexpr bool is_object() const { return (bits_ & 7) == 0 && bits_ != 0; }
  Object* as_object() const { return reinterpret_cast<Object*>(bits_); }

  // --- immediates ---
  static constexpr Value imm(Imm k, uint32_t payload = 0) {
    return from_bits((uint64_t(payload) << 8) | (uint64_t(k) << 4) | 2);
  }
  constexpr bool is_imm() const { return (bits_ & 15) == 2; }
  constexpr Imm imm_kind() const { return Imm((bits_ >> 4) & 15); }

  static constexpr Value character(uint32_t cp) { return imm(Imm::Char, cp); }
  constexpr bool is_char() const { return (bits_ & 0xff) == ((uint64_t(Imm::Char) << 4) | 2); }
  constexpr uint32_t as_char() const { return uint32_t(bits_ >> 8); }

  static constexpr Value boolean(bool b) { return b ? imm(Imm::True) : imm(Imm::False); }
  constexpr bool is_false() const { return bits_ == imm(Imm::False).bits_; }
  constexpr bool is_true() const { return !is_false(); }  // Scheme truthiness
  constexpr bool is_bool() const { return bits_ == imm(Imm::False).bits_ || bits_ == imm(Imm::True).bits_; }
  constexpr bool is_null() const { return bits_ == imm(Imm::Null).bits_; }
  constexpr bool is_void() const { return bits_ == imm(Imm::Void).bits_; }
  constexpr bool is_eof() const { return bits_ == imm(Imm::Eof).bits_; }
  constexpr bool is_undefined() const { return bits_ == imm(Imm::Undefined).bits_; }
  constexpr bool is_unsupplied() const { return bits_ == imm(Imm::Unsupplied).bits_; }
  constexpr bool is_empty_slot() const { return bits_ == 0; }

  constexpr bool operator==(const Value& o) const { return bits_ == o.bits_; }
  constexpr bool operator!=(const Value& o) const { return bits_ != o.bits_; }

 private:
  uint64_t bits_;
};

inline constexpr Value kFalse = Value::imm(Value::Imm::False);
inline constexpr Value kTrue = Value::imm(Value::Imm::True);
inline constexpr Value kNull = Value::imm(Value::Imm::Null);
inline constexpr Value kVoid = Value::imm(Value::Imm::Void);
inline constexpr Value kEof = Value::imm(Value::Imm::Eof);
// The value of a variable that is bound but not yet initialised (letrec,
// a global declared by a forward reference).
inline constexpr Value kUndefined = Value::imm(Value::Imm::Undefined);
// The value of an optional parameter the caller did not pass.
inline constexpr Value kUnsupplied = Value::imm(Value::Imm::Unsupplied);

}  // namespace ergo
