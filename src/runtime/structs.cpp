// structs.cpp — struct types and instances, their primitives, and the struct-defining forms.
#include "runtime/structs.hpp"

#include <vector>

#include "compile/compiler.hpp"
#include "read/printer.hpp"
#include "runtime/procs.hpp"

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

namespace {

std::string printed(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Print); }
std::string name_of(Value sym) { return std::string(symbol_name(sym)); }

uint32_t inherited_fields(Value st) {
  Value super = struct_type_super(st);
  return is_type(super, Type::StructType) ? struct_type_info(super)->nfields : 0;
}

// Number of constructor arguments: every field but the automatic ones.
uint32_t constructor_arity(Value st) {
  uint32_t n = 0;
  for (Value t = st; is_type(t, Type::StructType); t = struct_type_super(t))
    n += struct_type_info(t)->own_fields - struct_type_info(t)->own_auto;
  return n;
}

// ---------------------------------------------------------------------------
// Primitives made per struct type (data: see make_primitive_with_data)
// ---------------------------------------------------------------------------

// A constructor. data 0: the type; data 1: #f, or a vector giving for each
// argument the field it fills (define-record-type; other fields get #f).
Value p_construct(Interp& I, Value* a, int n) {
  Value st = primitive_data(a, 0);
  Value positions = primitive_data(a, 1);
  StructTypeInfo* info = struct_type_info(st);
  RootedValues fields(I.heap);
  fields.vec().assign(info->nfields, kFalse);
  if (is_vector(positions)) {
    for (int i = 0; i < n; ++i) fields[size_t(vector_data(positions)[i].as_fixnum())] = a[i];
  } else {
    // Lay the arguments out level by level, from the root type down.
    std::vector<Value> chain;
    for (Value t = st; is_type(t, Type::StructType); t = struct_type_super(t)) chain.push_back(t);
    size_t field = 0, arg = 0;
    for (size_t k = chain.size(); k-- > 0;) {
      StructTypeInfo* ti = struct_type_info(chain[k]);
      uint32_t given = ti->own_fields - ti->own_auto;
      for (uint32_t i = 0; i < given; ++i) fields[field++] = a[arg++];
      for (uint32_t i = 0; i < ti->own_auto; ++i) fields[field++] = as_generic(chain[k])->vals[kStAutoValue];
    }
  }
  Value guard = as_generic(st)->vals[kStGuard];
  if (!guard.is_false()) {
    // (guard field ... name) returns the values to store
    RootedValues args(I.heap);
    for (Value f : fields) args.push_back(f);
    args.push_back(struct_type_name(st));
    Value r = I.apply(guard, args.vec().data(), int(args.size()));
    if (info->nfields == 1) {
      fields[0] = r;
    } else {
      if (!is_type(r, Type::Values) || as_generic(r)->nvals != info->nfields) {
        throw_exn(I, ExnKind::Arity, "result arity mismatch;\n expected number of values not received\n  expected: " +
                                         std::to_string(info->nfields));
      }
      for (uint32_t i = 0; i < info->nfields; ++i) fields[i] = as_generic(r)->vals[i];
    }
  }
  return make_struct(I, st, fields.vec().data(), fields.size());
}

// (pred v): data 0 is the struct type
Value p_struct_pred(Interp&, Value* a, int) { return Value::boolean(struct_is_a(a[0], primitive_data(a, 0))); }

[[noreturn]] void not_an_instance(Interp& I, Value* a, Value st, Value given) {
  std::string who(symbol_name(as_generic(a[-1])->vals[0]));
  throw_wrong_type(I, who, name_of(struct_type_name(st)) + "?", given);
}

// (accessor s): data 0 the type, data 1 the field index
Value p_struct_ref(Interp& I, Value* a, int) {
  Value st = primitive_data(a, 0);
  if (!struct_is_a(a[0], st)) not_an_instance(I, a, st, a[0]);
  return struct_fields(a[0])[primitive_data(a, 1).as_fixnum()];
}

// (mutator s v): data 0 the type, data 1 the field index
Value p_struct_set(Interp& I, Value* a, int) {
  Value st = primitive_data(a, 0);
  if (!struct_is_a(a[0], st)) not_an_instance(I, a, st, a[0]);
  Value* slot = &struct_fields(a[0])[primitive_data(a, 1).as_fixnum()];
  I.heap.store(a[0].as_object(), slot, a[1]);
  return kVoid;
}

// ---------------------------------------------------------------------------
// Primitives used by the expansions of the forms
// ---------------------------------------------------------------------------

Value check_type(Interp& I, const char* who, Value v) {
  if (!is_type(v, Type::StructType)) throw_wrong_type(I, who, "struct-type?", v);
  return v;
}

// (%make-struct-type name super own-count auto-count auto-value
//                    transparent? props guard field-names)
// props: list of (property . value); prop:procedure is the one recognised.
Value p_make_struct_type(Interp& I, Value* a, int) {
  Value name = a[0], super = a[1];
  if (!super.is_false()) check_type(I, "struct", super);
  uint32_t own = uint32_t(a[2].as_fixnum()), autos = uint32_t(a[3].as_fixnum());
  Value st = make_struct_type(I, name, super, own, a[5].is_true(), false, a[8]);
  Generic* g = as_generic(st);
  struct_type_info(st)->own_auto = autos;
  g->vals[kStAutoValue] = a[4];
  g->vals[kStGuard] = a[7];
  Value prop_procedure = I.global_value("prop:procedure");
  for (Value l = a[6]; is_pair(l); l = cdr(l)) {
    Value prop = car(car(l)), v = cdr(car(l));
    if (prop == prop_procedure) g->vals[kStProcedure] = v;
  }
  return st;
}

// (%struct-constructor type name [positions])
Value p_struct_constructor(Interp& I, Value* a, int n) {
  Value st = check_type(I, "%struct-constructor", a[0]);
  Value positions = n > 2 ? a[2] : kFalse;
  int arity = is_vector(positions) ? int(vector_length(positions)) : int(constructor_arity(st));
  return I.make_primitive_with_data(symbol_name(a[1]), p_construct, arity, arity, {st, positions});
}

Value p_struct_predicate(Interp& I, Value* a, int) {
  Value st = check_type(I, "%struct-predicate", a[0]);
  return I.make_primitive_with_data(symbol_name(a[1]), p_struct_pred, 1, 1, {st});
}

// (%struct-accessor type own-index name) and (%struct-mutator ...)
Value p_struct_accessor(Interp& I, Value* a, int) {
  Value st = check_type(I, "%struct-accessor", a[0]);
  Value index = Value::fixnum(int64_t(inherited_fields(st)) + a[1].as_fixnum());
  return I.make_primitive_with_data(symbol_name(a[2]), p_struct_ref, 1, 1, {st, index});
}
Value p_struct_mutator(Interp& I, Value* a, int) {
  Value st = check_type(I, "%struct-mutator", a[0]);
  Value index = Value::fixnum(int64_t(inherited_fields(st)) + a[1].as_fixnum());
  return I.make_primitive_with_data(symbol_name(a[2]), p_struct_set, 2, 2, {st, index});
}

// (%struct-ref s i): field i of any instance (for prop:procedure field indexes)
Value p_struct_ref_any(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Struct)) throw_wrong_type(I, "%struct-ref", "struct?", a[0]);
  return struct_fields(a[0])[a[1].as_fixnum()];
}

// (%struct-type-field-count type): fields including inherited ones
Value p_struct_type_field_count(Interp& I, Value* a, int) {
  return Value::fixnum(struct_type_info(check_type(I, "%struct-type-field-count", a[0]))->nfields);
}

// (%struct-copy type s '((field . value) ...))
Value p_struct_copy(Interp& I, Value* a, int) {
  Value st = check_type(I, "struct-copy", a[0]);
  if (!struct_is_a(a[1], st)) throw_wrong_type(I, "struct-copy", name_of(struct_type_name(st)) + "?", a[1]);
  size_t n = struct_nfields(a[1]);
  RootedValues fields(I.heap);
  fields.vec().assign(struct_fields(a[1]), struct_fields(a[1]) + n);
  for (Value l = a[2]; is_pair(l); l = cdr(l)) {
    Value field = car(car(l));
    bool done = false;
    for (Value t = st; is_type(t, Type::StructType) && !done; t = struct_type_super(t)) {
      uint32_t base = inherited_fields(t), i = 0;
      for (Value names = as_generic(t)->vals[kStFieldNames]; is_pair(names); names = cdr(names), ++i) {
        if (car(names) == field) {
          fields[base + i] = cdr(car(l));
          done = true;
          break;
        }
      }
    }
    if (!done) throw_contract(I, "struct-copy", "accessor name not associated with the given structure type\n  field: " + printed(I, field));
  }
  return make_struct(I, struct_type_of(a[1]), fields.vec().data(), fields.size());
}

// (struct? v): an instance whose type is transparent
Value p_struct_p(Interp&, Value* a, int) {
  return Value::boolean(is_type(a[0], Type::Struct) && struct_type_info(struct_type_of(a[0]))->transparent);
}
Value p_struct_type_p(Interp&, Value* a, int) { return Value::boolean(is_type(a[0], Type::StructType)); }

// (struct->vector s): '#(struct:name field ...); opaque values give
// '#(struct:name ...)
Value p_struct_to_vector(Interp& I, Value* a, int) {
  Value s = a[0];
  bool is_struct = is_type(s, Type::Struct);
  bool open = is_struct && struct_type_info(struct_type_of(s))->transparent;
  std::string kind = is_struct ? name_of(struct_type_name(struct_type_of(s)))
                               : (is_procedure_value(I, s) ? "procedure" : "simple");
  RootedValues items(I.heap);
  items.push_back(I.intern("struct:" + kind));
  if (open) items.vec().insert(items.end(), struct_fields(s), struct_fields(s) + struct_nfields(s));
  else items.push_back(I.intern("..."));
  Value v = I.make_vector(items.size(), kFalse);
  std::copy(items.begin(), items.end(), vector_data(v));
  return v;
}

// ---------------------------------------------------------------------------
// The forms
// ---------------------------------------------------------------------------

// Builds expansions. Heads are identifiers that mean the top-level binding
// whatever the local scope (an Alias whose scope token is #t).
struct Builder {
  Interp& I;
  RootedValues keep;  // everything built, until the expansion is returned
  explicit Builder(Interp& interp) : I(interp), keep(interp.heap) {}

  Value id(const char* name) {
    Generic* g = I.heap.make_generic(Type::Alias, 2, 0);
    g->vals[0] = I.intern(name);
    g->vals[1] = kTrue;
    return hold(Value::object(g));
  }
  Value sym(const std::string& name) { return I.intern(name); }
  Value hold(Value v) {
    keep.push_back(v);
    return v;
  }
  Value list(std::initializer_list<Value> xs) { return hold(I.list(xs)); }
  Value list_of(const std::vector<Value>& xs) { return hold(I.list_from(xs.data(), xs.size())); }
  Value quote(Value v) { return list({id("quote"), v}); }
  Value define(Value name, Value expr) { return list({sym("define"), name, expr}); }
};

[[noreturn]] void bad(Interp& I, Value form, const std::string& what) { I.compiler().syntax_error(form, what); }

Value ident_symbol(Value v) { return identifier_symbol(v); }

std::vector<Value> list_items(Interp& I, Value form, Value l, const std::string& what) {
  std::vector<Value> out;  // the items are reachable from the form
  for (; is_pair(l); l = cdr(l)) out.push_back(car(l));
  if (!l.is_null()) bad(I, form, what);
  return out;
}

bool is_keyword_named(Value v, std::string_view name) { return is_keyword(v) && keyword_name(v) == name; }

// Replace (struct-field-index f) by f's position among the own fields.
Value replace_field_index(Interp& I, Builder& B, Value form, Value e, const std::vector<Value>& fields) {
  if (!is_pair(e)) return e;
  if (is_identifier(car(e)) && symbol_name(ident_symbol(car(e))) == "struct-field-index") {
    if (!is_pair(cdr(e)) || !is_identifier(car(cdr(e)))) bad(I, form, "bad struct-field-index");
    Value f = ident_symbol(car(cdr(e)));
    for (size_t i = 0; i < fields.size(); ++i)
      if (fields[i] == f) return Value::fixnum(int64_t(i));
    bad(I, form, "no field named " + name_of(f));
  }
  std::vector<Value> items;
  Value l = e;
  for (; is_pair(l); l = cdr(l)) items.push_back(replace_field_index(I, B, form, car(l), fields));
  return B.hold(I.list_from(items.data(), items.size(), l));
}

struct FieldSpec {
  Value name;
  bool is_mutable = false;
  bool is_auto = false;
};

// (struct name [super] (field ...) option ...)
// (define-struct name (field ...) option ...) | (define-struct (name super) (field ...) option ...)
Value expand_struct(Interp& I, Value form, bool old_style) {
  Builder B(I);
  std::vector<Value> parts = list_items(I, form, cdr(form), "bad syntax");
  size_t k = 0;
  Value name, super = kFalse;
  if (k >= parts.size()) bad(I, form, "bad syntax");
  if (old_style && is_pair(parts[k])) {
    std::vector<Value> ns = list_items(I, form, parts[k], "bad syntax");
    if (ns.size() != 2 || !is_identifier(ns[0]) || !is_identifier(ns[1])) bad(I, form, "bad syntax");
    name = ident_symbol(ns[0]);
    super = ident_symbol(ns[1]);
    ++k;
  } else {
    if (!is_identifier(parts[k]))
      bad(I, form, "expected an identifier for the structure type name\n  at: " + printed(I, parts[k]));
    name = ident_symbol(parts[k++]);
    if (!old_style && k < parts.size() && is_identifier(parts[k])) super = ident_symbol(parts[k++]);
  }
  if (k >= parts.size() || !(is_pair(parts[k]) || parts[k].is_null())) {
    bad(I, form, "bad syntax;\n expected a parenthesized sequence of field descriptions" +
                     std::string(k < parts.size() ? "\n  at: " + printed(I, parts[k]) : ""));
  }
  std::vector<FieldSpec> fields;
  for (Value f : list_items(I, form, parts[k++], "bad syntax")) {
    FieldSpec spec;
    if (is_identifier(f)) {
      spec.name = ident_symbol(f);
    } else {
      std::vector<Value> fs = list_items(I, form, f, "bad syntax");
      if (fs.empty() || !is_identifier(fs[0])) bad(I, form, "bad field description\n  at: " + printed(I, f));
      spec.name = ident_symbol(fs[0]);
      for (size_t i = 1; i < fs.size(); ++i) {
        if (is_keyword_named(fs[i], "mutable")) spec.is_mutable = true;
        else if (is_keyword_named(fs[i], "auto")) spec.is_auto = true;
        else bad(I, form, "unrecognized field-specification keyword\n  at: " + printed(I, fs[i]));
      }
    }
    fields.push_back(spec);
  }

  bool all_mutable = false, transparent = false;
  std::vector<Value> constructors;
  bool default_constructor = true;
  Value auto_value = kFalse, guard = kFalse;
  std::vector<Value> props;  // (cons prop value) forms
  std::vector<Value> own_names;
  for (auto& f : fields) own_names.push_back(f.name);
  auto option_arg = [&](Value kw) {
    if (k >= parts.size()) bad(I, form, "missing argument for " + printed(I, kw));
    return parts[k++];
  };
  Value super_type = super.is_false() ? kFalse : B.sym("struct:" + name_of(super));
  while (k < parts.size()) {
    Value opt = parts[k++];
    if (!is_keyword(opt)) bad(I, form, "expected a struct-specification keyword\n  at: " + printed(I, opt));
    std::string_view o = keyword_name(opt);
    if (o == "mutable") {
      all_mutable = true;
    } else if (o == "transparent" || o == "prefab") {
      transparent = true;
    } else if (o == "authentic" || o == "sealed" || o == "omit-define-syntaxes") {
    } else if (o == "constructor-name" || o == "extra-constructor-name") {
      Value c = option_arg(opt);
      if (!is_identifier(c)) bad(I, form, "expected an identifier\n  at: " + printed(I, c));
      if (o == "constructor-name") default_constructor = false;
      constructors.push_back(ident_symbol(c));
    } else if (o == "auto-value") {
      auto_value = option_arg(opt);
    } else if (o == "guard") {
      guard = option_arg(opt);
    } else if (o == "inspector") {
      Value insp = option_arg(opt);
      transparent = insp.is_false();
    } else if (o == "property") {
      Value prop = option_arg(opt);
      Value val = replace_field_index(I, B, form, option_arg(opt), own_names);
      if (val.is_fixnum()) {
        // a field index: the field holds the procedure to apply
        val = B.list({B.id("%struct-field-caller"), super_type, val});
      }
      props.push_back(B.list({B.id("cons"), prop, val}));
    } else {
      bad(I, form, "unrecognized struct-specification keyword\n  at: " + printed(I, opt));
    }
  }
  if (default_constructor) constructors.insert(constructors.begin(), old_style ? B.sym("make-" + name_of(name)) : name);

  uint32_t autos = 0;
  for (auto& f : fields) autos += f.is_auto;
  std::string base = name_of(name);
  Value type_name = B.sym("struct:" + base);
  std::vector<Value> props_call{B.id("list")};
  props_call.insert(props_call.end(), props.begin(), props.end());
  std::vector<Value> out{B.sym("begin")};
  out.push_back(B.define(type_name, B.list({B.id("%make-struct-type"), B.quote(name), super_type,
                                            Value::fixnum(int64_t(fields.size())), Value::fixnum(autos), auto_value,
                                            Value::boolean(transparent), B.list_of(props_call), guard,
                                            B.quote(B.list_of(own_names))})));
  for (Value c : constructors)
    out.push_back(B.define(c, B.list({B.id("%struct-constructor"), type_name, B.quote(c)})));
  Value pred = B.sym(base + "?");
  out.push_back(B.define(pred, B.list({B.id("%struct-predicate"), type_name, B.quote(pred)})));
  for (size_t i = 0; i < fields.size(); ++i) {
    Value acc = B.sym(base + "-" + name_of(fields[i].name));
    out.push_back(B.define(acc, B.list({B.id("%struct-accessor"), type_name, Value::fixnum(int64_t(i)), B.quote(acc)})));
    if (all_mutable || fields[i].is_mutable) {
      Value mut = B.sym("set-" + base + "-" + name_of(fields[i].name) + "!");
      out.push_back(B.define(mut, B.list({B.id("%struct-mutator"), type_name, Value::fixnum(int64_t(i)), B.quote(mut)})));
    }
  }
  return B.list_of(out);
}

Value m_struct(Interp& I, Value* a, int) { return expand_struct(I, a[0], false); }
Value m_define_struct(Interp& I, Value* a, int) { return expand_struct(I, a[0], true); }

// (define-record-type type (ctor field ...) pred (field accessor [modifier]) ...)
// The constructor spec may also be a bare identifier (every field) or #f.
Value m_define_record_type(Interp& I, Value* a, int) {
  Value form = a[0];
  Builder B(I);
  std::vector<Value> parts = list_items(I, form, cdr(form), "bad syntax");
  if (parts.size() < 3 || !is_identifier(parts[0]) || !is_identifier(parts[2])) bad(I, form, "bad syntax");
  Value type = ident_symbol(parts[0]);
  std::vector<Value> field_names, accessors;
  for (size_t i = 3; i < parts.size(); ++i) {
    std::vector<Value> spec = list_items(I, form, parts[i], "bad field specification");
    if (spec.empty() || spec.size() > 3) bad(I, form, "bad field specification\n  at: " + printed(I, parts[i]));
    for (Value x : spec)
      if (!is_identifier(x)) bad(I, form, "bad field specification\n  at: " + printed(I, parts[i]));
    field_names.push_back(ident_symbol(spec[0]));
  }
  std::vector<Value> out{B.sym("begin")};
  out.push_back(B.define(type, B.list({B.id("%make-struct-type"), B.quote(type), kFalse,
                                       Value::fixnum(int64_t(field_names.size())), Value::fixnum(0), kFalse, kFalse,
                                       B.list({B.id("list")}), kFalse, B.quote(B.list_of(field_names))})));
  Value ctor_spec = parts[1];
  if (!ctor_spec.is_false()) {
    Value ctor;
    std::vector<Value> args;
    if (is_identifier(ctor_spec)) {
      ctor = ident_symbol(ctor_spec);
      args = field_names;
    } else {
      std::vector<Value> cs = list_items(I, form, ctor_spec, "bad constructor specification");
      if (cs.empty() || !is_identifier(cs[0])) bad(I, form, "bad constructor specification");
      ctor = ident_symbol(cs[0]);
      for (size_t i = 1; i < cs.size(); ++i) args.push_back(ident_symbol(cs[i]));
    }
    Value positions = B.hold(I.make_vector(args.size(), kFalse));
    for (size_t i = 0; i < args.size(); ++i) {
      size_t p = 0;
      while (p < field_names.size() && field_names[p] != args[i]) ++p;
      if (p == field_names.size()) bad(I, form, "constructor argument is not a field: " + name_of(args[i]));
      vector_data(positions)[i] = Value::fixnum(int64_t(p));
    }
    out.push_back(B.define(ctor, B.list({B.id("%struct-constructor"), type, B.quote(ctor), B.quote(positions)})));
  }
  Value pred = ident_symbol(parts[2]);
  out.push_back(B.define(pred, B.list({B.id("%struct-predicate"), type, B.quote(pred)})));
  for (size_t i = 3; i < parts.size(); ++i) {
    std::vector<Value> spec = list_items(I, form, parts[i], "bad field specification");
    Value index = Value::fixnum(int64_t(i - 3));
    if (spec.size() > 1) {
      Value acc = ident_symbol(spec[1]);
      out.push_back(B.define(acc, B.list({B.id("%struct-accessor"), type, index, B.quote(acc)})));
    }
    if (spec.size() > 2) {
      Value mut = ident_symbol(spec[2]);
      out.push_back(B.define(mut, B.list({B.id("%struct-mutator"), type, index, B.quote(mut)})));
    }
  }
  return B.list_of(out);
}

// (struct-copy id expr [field expr] ...)
Value m_struct_copy(Interp& I, Value* a, int) {
  Value form = a[0];
  Builder B(I);
  std::vector<Value> parts = list_items(I, form, cdr(form), "bad syntax");
  if (parts.size() < 2 || !is_identifier(parts[0])) bad(I, form, "bad syntax");
  std::vector<Value> updates{B.id("list")};
  for (size_t i = 2; i < parts.size(); ++i) {
    std::vector<Value> u = list_items(I, form, parts[i], "bad syntax");
    if (u.size() != 2 || !is_identifier(u[0])) bad(I, form, "bad syntax\n  at: " + printed(I, parts[i]));
    updates.push_back(B.list({B.id("cons"), B.quote(ident_symbol(u[0])), u[1]}));
  }
  return B.list({B.id("%struct-copy"), B.sym("struct:" + name_of(ident_symbol(parts[0]))), parts[1], B.list_of(updates)});
}

const PrimDef kStructPrims[] = {
    {"%make-struct-type", p_make_struct_type, 9, 9},
    {"%struct-constructor", p_struct_constructor, 2, 3},
    {"%struct-predicate", p_struct_predicate, 2, 2},
    {"%struct-accessor", p_struct_accessor, 3, 3},
    {"%struct-mutator", p_struct_mutator, 3, 3},
    {"%struct-ref", p_struct_ref_any, 2, 2},
    {"%struct-type-field-count", p_struct_type_field_count, 1, 1},
    {"%struct-copy", p_struct_copy, 3, 3},
    {"struct?", p_struct_p, 1, 1},
    {"struct-type?", p_struct_type_p, 1, 1},
    {"struct->vector", p_struct_to_vector, 1, 1},
};

}  // namespace

void register_struct_primitives(Interp& I) {
  I.define_primitives(kStructPrims);
  I.define_global("prop:procedure", I.symbols.uninterned("prop:procedure"));
  Compiler& C = I.compiler();
  C.define_native_macro("struct", m_struct);
  C.define_native_macro("define-struct", m_define_struct);
  C.define_native_macro("define-record-type", m_define_record_type);
  C.define_native_macro("struct-copy", m_struct_copy);

  // Predicates and accessors of the exn hierarchy (kExnTypes).
  Value exn = struct_type_super(I.exn_type(ExnKind::Fail));
  I.define_global("exn?", I.make_primitive_with_data("exn?", p_struct_pred, 1, 1, {exn}));
  I.define_global("exn-message", I.make_primitive_with_data("exn-message", p_struct_ref, 1, 1, {exn, Value::fixnum(0)}));
  I.define_global("exn-continuation-marks",
                  I.make_primitive_with_data("exn-continuation-marks", p_struct_ref, 1, 1, {exn, Value::fixnum(1)}));
  for (const ExnTypeDef& d : kExnTypes) {
    std::string pred = std::string(d.name) + "?";
    I.define_global(pred, I.make_primitive_with_data(pred, p_struct_pred, 1, 1, {I.exn_type(d.kind)}));
  }
  // Constructors of the exn types: (exn:fail message marks) ...
  I.define_global("exn", I.make_primitive_with_data("exn", p_construct, 2, 2, {exn, kFalse}));
  I.define_global("make-exn", I.make_primitive_with_data("make-exn", p_construct, 2, 2, {exn, kFalse}));
  for (const ExnTypeDef& d : kExnTypes) {
    I.define_global(d.name, I.make_primitive_with_data(d.name, p_construct, 2, 2, {I.exn_type(d.kind), kFalse}));
    std::string maker = std::string("make-") + d.name;
    I.define_global(maker, I.make_primitive_with_data(maker, p_construct, 2, 2, {I.exn_type(d.kind), kFalse}));
  }
}

}  // namespace ergo
