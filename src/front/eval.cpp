// eval.cpp — evaluating data, strings and files: read, compile, run; the eval and load procedures.
#include "front/eval.hpp"

#include <fstream>
#include <sstream>

#include "front/compiler.hpp"
#include "data/port.hpp"
#include "read/reader.hpp"
#include "runtime/format.hpp"

namespace ergo {

namespace {

std::string dirname_of(const std::string& path) {
  size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

Value eval(Interp& I, Value datum, bool may_be_cyclic) {
  Compiler& C = I.compiler();
  RootedValue keep(I.heap, datum);
  if (may_be_cyclic) C.reject_cyclic_code(datum);
  for (size_t steps = 0;; ++steps) {
    bool expanded = false;
    if (steps >= I.limits.macro_expansion_depth) C.expansion_too_deep(datum);
    Value form = C.expand_once(datum, &expanded);
    if (expanded) {
      may_be_cyclic = true;  // a transformer's output is not the reader's
      datum = form;
      keep.set(datum);
      continue;
    }
    break;
  }
  if (is_pair(datum) && car(datum) == I.intern("begin") && C.special_form(I.intern("begin"))) {
    Value result = kVoid;
    RootedValue rest(I.heap, cdr(datum));
    for (Value l = cdr(datum); is_pair(l); l = cdr(l)) {
      rest.set(l);
      result = eval(I, car(l), may_be_cyclic);
    }
    return result;
  }
  Value thunk = C.compile_toplevel(datum);
  return I.apply(thunk, nullptr, 0);
}

// Reads and evaluates every datum of a port in order; the value of the last (void if none).
static Value eval_port(Interp& I, Port& port, uint32_t fid) {
  Reader r(I, port, fid);
  Value result = kVoid;
  for (;;) {
    Value d = r.read();
    if (d.is_eof()) break;
    result = eval(I, d, r.last_may_be_cyclic());
  }
  return result;
}

Value eval_string(Interp& I, std::string_view text, std::string_view source_name) {
  uint32_t fid = I.file_id(std::string(source_name));
  StringInputPort port{std::string(text), std::string(source_name)};
  return eval_port(I, port, fid);
}

Value load_file(Interp& I, const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    throw_exn(I, ExnKind::Filesystem,
              "open-input-file: cannot open input file\n  path: " + path + "\n  system error: No such file or directory; errno=2");
  }
  std::stringstream ss;
  ss << f.rdbuf();
  I.load_dirs.push_back(dirname_of(path));
  struct Pop {
    std::vector<std::string>& v;
    ~Pop() { v.pop_back(); }
  } pop{I.load_dirs};
  uint32_t fid = I.file_id(path);
  StringInputPort port{ss.str(), path};
  return eval_port(I, port, fid);
}

Value include_forms(Interp& I, Value form) {
  SrcLoc loc = Compiler::location_of(form);
  std::string base = loc.known() ? dirname_of(I.file_name(loc.file)) : (I.load_dirs.empty() ? "." : I.load_dirs.back());
  RootedValues all(I.heap);
  for (Value l = cdr(form); is_pair(l); l = cdr(l)) {
    Value f = car(l);
    if (!is_string(f)) I.compiler().syntax_error(form, "bad syntax (not a path string)");
    std::string rel = utf8_encode(std::u32string_view(string_data(f), string_length(f)));
    // A file named without a directory includes its neighbours by their
    // bare names (as Racket's complete paths have no "./" there).
    bool bare = loc.known() && I.file_name(loc.file).find('/') == std::string::npos;
    std::string path = !rel.empty() && rel[0] == '/' ? rel : bare ? rel : base + "/" + rel;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      std::string where = I.format_srcloc(loc);
      throw_exn(I, ExnKind::Filesystem,
                (where.empty() ? "" : where + ": ") + "include: cannot open file\n  path: " + path);
    }
    std::stringstream ss;
    ss << in.rdbuf();
    StringInputPort port{ss.str(), path};
    Reader r(I, port, I.file_id(path));
    for (;;) {
      Value d = r.read();
      if (d.is_eof()) break;
      all.push_back(d);
    }
  }
  return I.list_from(all.vec().data(), all.size());
}

// ---------------------------------------------------------------------------
// eval and load
// ---------------------------------------------------------------------------

namespace {

Value p_eval(Interp& I, Value* a, int) { return eval(I, a[0]); }

Value p_load(Interp& I, Value* a, int) {
  if (!is_string(a[0])) throw_wrong_type(I, "load", "path-string?", a[0]);
  std::string path = string_utf8(a[0]);
  if (!path.empty() && path[0] != '/' && !I.load_dirs.empty()) path = I.load_dirs.back() + "/" + path;
  return load_file(I, path);
}

const PrimDef kEvalPrims[] = {
    {"eval", p_eval, 1, 2},
    {"load", p_load, 1, 1},
};

}  // namespace

void register_eval_primitives(Interp& I) { I.define_primitives(kEvalPrims); }

}  // namespace ergo
