// struct_forms.cpp — the struct-defining forms: struct, define-struct, define-record-type, struct-copy.
#include <vector>

#include "front/compiler.hpp"
#include "data/structs.hpp"
#include "print/printer.hpp"

namespace ergo {

namespace {

std::string printed(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Print); }
std::string name_of(Value sym) { return std::string(symbol_name(sym)); }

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

}  // namespace

// The forms expand into calls of the primitives of runtime/struct_prims.cpp.
void register_struct_forms(Interp& I) {
  Compiler& C = I.compiler();
  C.define_native_macro("struct", m_struct);
  C.define_native_macro("define-struct", m_define_struct);
  C.define_native_macro("define-record-type", m_define_record_type);
  C.define_native_macro("struct-copy", m_struct_copy);
}

}  // namespace ergo
