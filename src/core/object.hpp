// object.hpp — heap object header, type tags, and the layout of every object kind.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

#include "core/value.hpp"

namespace ergo {

// Every heap object starts with one 64-bit header word:
//
//   bits  0..7   Type
//   bit   8      kLogged: the object is in the collector's remembered set
//   bit   9      kLargeMark: mark bit of an object in the large-object space
//   bit  10      kFinalize: the collector calls the object's finalizer when
//                it dies (Native objects)
//   bits 11..15  flags whose meaning depends on the type (kFlagA..kFlagE)
//   bits 16..63  a 48-bit payload: the source location of a Pair read from a
//                file (see SrcLoc), unused otherwise
//
// Two layouts exist. Pair (header, car, cdr: 24 bytes) and Flonum (header,
// double: 16 bytes) are fixed. Every other type has the generic layout
//
//   header | uint32 nvals | uint32 nraw | Value vals[nvals] | nraw raw bytes
//
// where the collector traces exactly the nvals Values and never looks inside
// the raw bytes. A new kind of object therefore needs no collector code: it
// chooses its Type, its Value fields and its raw payload.
enum class Type : uint8_t {
  Pair,
  Flonum,
  // generic layout from here on
  Symbol,       // vals: [global cell or empty]; raw: u64 hash, utf-8 name
  Keyword,      // vals: []; raw: utf-8 name (without "#:")
  String,       // vals: []; raw: char32_t code points (the length is nraw/4)
  Bytes,        // raw: bytes
  Bignum,       // raw: int32 sign/size (GMP convention), then limbs
  Ratnum,       // vals: [numerator, denominator] (an exact non-integer)
  Complex,      // vals: [real part, imaginary part] (a non-real number: see data/numbers.hpp)
  Vector,       // vals: the elements
  Box,          // vals: [contents]
  Cell,         // global variable: vals: [value, symbol]
  Closure,      // vals: [code, free variables...]
  CaseLambda,   // vals: [name, clause closures...]
  Primitive,    // vals: [name]; raw: PrimitiveInfo
  Code,         // compiled lambda body: see core/code.hpp
  Values,       // multiple values: vals: the values (never exactly one)
  HashTable,    // see runtime/hash.hpp
  StructType,   // see runtime/structs.hpp
  Struct,       // vals: [struct type, fields...]
  Promise,      // vals: [forced?, value or thunk]
  Parameter,    // vals: [value, guard]
  Continuation, // see vm/control.hpp
  EscapeCont,
  Alias,        // an identifier renamed by a hygienic macro: vals: [base identifier, scope token]
  Macro,        // vals: [transformer, kind]
  Native,       // raw: NativeSlot (a C++ object and its finalizer); vals: optional
  Port,         // raw: NativeSlot whose ptr is a Port (runtime/port.hpp)
  Regexp,       // raw: NativeSlot whose ptr is a compiled regexp; vals: [source string]
  Environment,
  Other,
  // The object kinds of the layers above the core: each layer numbers its
  // own in its header from the end of the layer below's, starting here
  // (ERGO: ergo/types.hpp; threads and channels: online/types.hpp).
  kFirstExtension,
  kCount = 64
};

constexpr uint64_t kLogged = uint64_t(1) << 8;
constexpr uint64_t kLargeMark = uint64_t(1) << 9;
constexpr uint64_t kFinalize = uint64_t(1) << 10;
constexpr uint64_t kFlagA = uint64_t(1) << 11;
constexpr uint64_t kFlagB = uint64_t(1) << 12;
constexpr uint64_t kFlagC = uint64_t(1) << 13;
constexpr uint64_t kFlagD = uint64_t(1) << 14;
constexpr uint64_t kFlagE = uint64_t(1) << 15;

struct Object {
  uint64_t header;

  Type type() const { return Type(header & 0xff); }
  bool has(uint64_t flag) const { return (header & flag) != 0; }
  void set(uint64_t flag) { header |= flag; }
  void clear(uint64_t flag) { header &= ~flag; }
  uint64_t payload() const { return header >> 16; }
  void set_payload(uint64_t p) { header = (header & 0xffff) | (p << 16); }
};

struct Pair : Object {
  Value car;
  Value cdr;
};

struct Flonum : Object {
  double value;
};

struct Generic : Object {
  uint32_t nvals;
  uint32_t nraw;
  Value vals[];  // followed by nraw raw bytes

  unsigned char* raw() { return reinterpret_cast<unsigned char*>(vals + nvals); }
  const unsigned char* raw() const { return reinterpret_cast<const unsigned char*>(vals + nvals); }
};

inline constexpr size_t kGenericHeaderBytes = sizeof(Generic);

// Size in bytes of any object, rounded up to 8.
inline size_t object_size(const Object* o) {
  switch (o->type()) {
    case Type::Pair: return sizeof(Pair);
    case Type::Flonum: return sizeof(Flonum);
    default: {
      auto g = static_cast<const Generic*>(o);
      return (sizeof(Generic) + size_t(g->nvals) * 8 + g->nraw + 7) & ~size_t(7);
    }
  }
}

// A source location packed into 48 bits: file id (16), line (20), column (12).
// Columns and lines beyond the field widths saturate.
struct SrcLoc {
  uint32_t file = 0;  // 0: unknown
  uint32_t line = 0;
  uint32_t col = 0;

  uint64_t pack() const {
    uint64_t l = line > 0xfffff ? 0xfffff : line;
    uint64_t c = col > 0xfff ? 0xfff : col;
    return (uint64_t(file & 0xffff) << 32) | (l << 12) | c;
  }
  static SrcLoc unpack(uint64_t p) {
    return SrcLoc{uint32_t((p >> 32) & 0xffff), uint32_t((p >> 12) & 0xfffff), uint32_t(p & 0xfff)};
  }
  bool known() const { return file != 0; }
};

// Pair flag: kFlagA set means the header payload holds a SrcLoc.
constexpr uint64_t kPairHasLoc = kFlagA;
// Pair flag: the pair is known to start a proper list (set by list?, see
// runtime/list_prims.cpp). Sound while no marked pair's cdr changes: C++ code
// may only change the cdr of a pair still being built, and set-cdr! turns
// the marks off for good (Interp::list_memo_off) when it changes a marked one.
constexpr uint64_t kPairIsList = kFlagB;

// ---------------------------------------------------------------------------
// Typed views and predicates
// ---------------------------------------------------------------------------

inline bool is_type(Value v, Type t) { return v.is_object() && v.as_object()->type() == t; }
inline bool is_pair(Value v) { return is_type(v, Type::Pair); }
inline bool is_symbol(Value v) { return is_type(v, Type::Symbol); }
inline bool is_string(Value v) { return is_type(v, Type::String); }
inline bool is_flonum(Value v) { return is_type(v, Type::Flonum); }
inline bool is_vector(Value v) { return is_type(v, Type::Vector); }
inline bool is_keyword(Value v) { return is_type(v, Type::Keyword); }
inline bool is_closure(Value v) { return is_type(v, Type::Closure); }
inline bool is_primitive(Value v) { return is_type(v, Type::Primitive); }

inline Pair* as_pair(Value v) { return static_cast<Pair*>(v.as_object()); }
inline Generic* as_generic(Value v) { return static_cast<Generic*>(v.as_object()); }
inline Value car(Value v) { return as_pair(v)->car; }
inline Value cdr(Value v) { return as_pair(v)->cdr; }
inline double flonum_value(Value v) { return static_cast<Flonum*>(v.as_object())->value; }

// Symbol: vals[0] is its global Cell (empty until first needed); raw = u64
// hash followed by the utf-8 name.
inline std::string_view symbol_name(Value sym) {
  auto g = as_generic(sym);
  return std::string_view(reinterpret_cast<const char*>(g->raw() + 8), g->nraw - 8);
}
inline uint64_t symbol_hash(Value sym) {
  uint64_t h;
  std::memcpy(&h, as_generic(sym)->raw(), 8);
  return h;
}
inline std::string_view keyword_name(Value kw) {
  auto g = as_generic(kw);
  return std::string_view(reinterpret_cast<const char*>(g->raw()), g->nraw);
}

// String: code points; the length is nraw / 4.
inline size_t string_length(Value s) { return as_generic(s)->nraw / 4; }
inline char32_t* string_data(Value s) { return reinterpret_cast<char32_t*>(as_generic(s)->raw()); }
// String flag: the string is immutable (a literal).
constexpr uint64_t kStringImmutable = kFlagA;

// Vector: the elements. Flag: immutable (a literal).
inline size_t vector_length(Value v) { return as_generic(v)->nvals; }
inline Value* vector_data(Value v) { return as_generic(v)->vals; }
constexpr uint64_t kVectorImmutable = kFlagA;

// Cell: a global variable.
inline Value& cell_value(Value c) { return as_generic(c)->vals[0]; }
inline Value cell_symbol(Value c) { return as_generic(c)->vals[1]; }
// Cell flags.
// kCellStoreHook: set! stores through Interp::hooks.store_hook (ERGO marks
// its fluents so). kCellConstant: a builtin that the compiler may inline.
constexpr uint64_t kCellStoreHook = kFlagA;
constexpr uint64_t kCellConstant = kFlagB;

// Box: one mutable slot.
inline Value& box_value(Value b) { return as_generic(b)->vals[0]; }

}  // namespace ergo
