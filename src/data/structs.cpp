// structs.cpp — struct types and instances: making them and testing membership.
#include "data/structs.hpp"

#include <vector>


namespace ergo {

Value make_struct_type(Interp& I, Value name, Value super, uint32_t own_fields, bool transparent,
                       bool mutable_fields, Value field_names) {
  Generic* g = I.heap.make_generic(Type::StructType, kStValCount, sizeof(StructTypeInfo));
  g->vals[kStName] = name;
  g->vals[kStSuper] = super;
  g->vals[kStProcedure] = kFalse;
  g->vals[kStFieldNames] = field_names;
  g->vals[kStGuard] = kFalse;
  g->vals[kStAutoValue] = kFalse;
  auto* info = reinterpret_cast<StructTypeInfo*>(g->raw());
  uint32_t inherited = is_type(super, Type::StructType) ? struct_type_info(super)->nfields : 0;
  info->nfields = inherited + own_fields;
  info->own_fields = own_fields;
  info->own_auto = 0;
  info->transparent = transparent;
  info->mutable_fields = mutable_fields;
  info->prefab = false;
  info->racket_set = false;
  return Value::object(g);
}

Value make_struct(Interp& I, Value type, const Value* fields, size_t n) {
  Generic* g = I.heap.make_generic(Type::Struct, uint32_t(n + 1), 0);
  g->vals[0] = type;
  for (size_t i = 0; i < n; ++i) g->vals[1 + i] = fields[i];
  return Value::object(g);
}

bool struct_is_a(Value v, Value st) {
  if (!is_type(v, Type::Struct)) return false;
  for (Value t = struct_type_of(v); is_type(t, Type::StructType); t = struct_type_super(t))
    if (t == st) return true;
  return false;
}

}  // namespace ergo
