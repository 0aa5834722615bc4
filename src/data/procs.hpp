// procs.hpp — what counts as a procedure, and whether it accepts n arguments.
#pragma once

#include "core/code.hpp"
#include "core/interp.hpp"

namespace ergo {

// procedure?: closures, primitives, case-lambdas, continuations, parameters,
// and structs whose type has prop:procedure.
inline bool is_procedure_value(Interp& I, Value f) {
  if (!f.is_object()) return false;
  switch (f.as_object()->type()) {
    case Type::Closure:
    case Type::Primitive:
    case Type::CaseLambda:
    case Type::Continuation:
    case Type::EscapeCont:
    case Type::Parameter: return true;
    case Type::Struct: return !I.struct_procedure(f).is_false();
    default: return false;
  }
}

inline bool code_accepts(Value code, int n) {
  const CodeInfo* ci = code_info(code);
  return n >= ci->nreq && (ci->rest || n <= ci->nreq + ci->nopt);
}

// procedure-arity-includes? for a procedure f (unknown kinds say yes).
inline bool accepts_args(Interp& I, Value f, int n) {
  switch (f.as_object()->type()) {
    case Type::Closure: return code_accepts(closure_code(f), n);
    case Type::Primitive: {
      auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw());
      return n >= info->min_args && (info->max_args < 0 || n <= info->max_args);
    }
    case Type::CaseLambda: {
      auto g = as_generic(f);
      for (uint32_t i = 1; i < g->nvals; ++i)
        if (code_accepts(closure_code(g->vals[i]), n)) return true;
      return false;
    }
    case Type::Parameter: return n <= 1;
    case Type::Struct: {
      Value p = I.struct_procedure(f);
      return is_procedure_value(I, p) ? accepts_args(I, p, n + 1) : true;
    }
    default: return true;
  }
}

}  // namespace ergo
