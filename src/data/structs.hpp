// structs.hpp — struct types and instances (Racket struct, define-struct, define-record-type, exn).
#pragma once

#include <string_view>

#include "core/interp.hpp"

namespace ergo {

// StructType object (generic layout):
//   vals [name (symbol), super type or #f, procedure or #f,
//         field names (list of symbols, own fields only), guard or #f,
//         auto value]
//   raw  StructTypeInfo
// The procedure (prop:procedure) is called with the instance first and
// then the arguments of the application; a field-index property is turned
// into such a procedure when the type is made.
//
// Struct instance: vals [type, field 0, ..., field n-1]; the fields of the
// supertypes come first. A type's own automatic fields (#:auto) are its last
// own fields; constructors do not take them and store the auto value.
enum StructTypeVal : uint32_t {
  kStName = 0,
  kStSuper,
  kStProcedure,
  kStFieldNames,
  kStGuard,
  kStAutoValue,
  kStValCount
};

struct StructTypeInfo {
  uint32_t nfields;      // all fields including inherited ones
  uint32_t own_fields;   // fields this type adds (automatic ones included)
  uint32_t own_auto;     // automatic fields among own_fields
  bool transparent;      // #:transparent (prints its fields, equal? by fields)
  bool mutable_fields;   // #:mutable on the whole type
  bool prefab;
  bool racket_set;      // the type of racket/set's sets (lib/ergo/sets.scm): one
                        // field, the hash table whose keys are the elements; the
                        // printer shows (set ...) or #<set: ...>, `for` iterates the keys
};

inline StructTypeInfo* struct_type_info(Value st) {
  return reinterpret_cast<StructTypeInfo*>(as_generic(st)->raw());
}
inline Value struct_type_of(Value s) { return as_generic(s)->vals[0]; }
inline Value* struct_fields(Value s) { return as_generic(s)->vals + 1; }
inline size_t struct_nfields(Value s) { return as_generic(s)->nvals - 1; }
inline Value struct_type_name(Value st) { return as_generic(st)->vals[kStName]; }
inline Value struct_type_super(Value st) { return as_generic(st)->vals[kStSuper]; }

// A racket/set set (see StructTypeInfo::racket_set), and its hash table.
inline bool is_racket_set(Value v) {
  return is_type(v, Type::Struct) && struct_type_info(struct_type_of(v))->racket_set;
}
inline Value racket_set_table(Value set) { return struct_fields(set)[0]; }

// Create a struct type (no automatic fields, no guard, no procedure).
Value make_struct_type(Interp& I, Value name, Value super, uint32_t own_fields, bool transparent,
                       bool mutable_fields, Value field_names);
// Allocate an instance (fields from args).
Value make_struct(Interp& I, Value type, const Value* fields, size_t n);
// Is v an instance of st or of a subtype?
bool struct_is_a(Value v, Value st);

// The struct primitives, and the forms struct, define-struct,
// define-record-type and struct-copy (native macros).

}  // namespace ergo
