// structs.hpp — struct types and instances (Racket struct, define-record-type, exn).
#pragma once

#include <string_view>

#include "core/interp.hpp"

namespace ergo {

// StructType object (generic layout):
//   vals [name (symbol), super type or #f, procedure property or #f,
//         field names (vector of symbols), guard or #f]
//   raw  StructTypeInfo
// Struct instance: vals [type, field 0, ..., field n-1]; the fields of
// supertypes come first.
enum StructTypeVal : uint32_t {
  kStName = 0,
  kStSuper,
  kStProcedure,  // prop:procedure: a procedure, or a fixnum field index
  kStFieldNames,
  kStGuard,
  kStValCount
};

struct StructTypeInfo {
  uint32_t nfields;      // all fields including inherited ones
  uint32_t own_fields;   // fields this type adds
  bool transparent;      // #:transparent (prints its fields, equal? by fields)
  bool mutable_fields;   // #:mutable
  bool prefab;
};

inline StructTypeInfo* struct_type_info(Value st) {
  return reinterpret_cast<StructTypeInfo*>(as_generic(st)->raw());
}
inline Value struct_type_of(Value s) { return as_generic(s)->vals[0]; }
inline Value* struct_fields(Value s) { return as_generic(s)->vals + 1; }
inline size_t struct_nfields(Value s) { return as_generic(s)->nvals - 1; }
inline Value struct_type_name(Value st) { return as_generic(st)->vals[kStName]; }

// Create a struct type.
Value make_struct_type(Interp& I, Value name, Value super, uint32_t own_fields, bool transparent,
                       bool mutable_fields, Value field_names);
// Allocate an instance (fields from args).
Value make_struct(Interp& I, Value type, const Value* fields, size_t n);
// Is v an instance of st or of a subtype?
bool struct_is_a(Value v, Value st);

void register_struct_primitives(Interp& I);

}  // namespace ergo
