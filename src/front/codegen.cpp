// codegen.cpp — closure conversion (free variables, boxes) and bytecode emission.
#include "front/codegen.hpp"
#include "front/compiler.hpp"

#include <unordered_map>

#include "core/code.hpp"
#include "print/printer.hpp"
#include "front/opcodes.hpp"

namespace ergo {

namespace {

bool is_ancestor(const LambdaNode* anc, const LambdaNode* l) {
  for (; l; l = l->parent)
    if (l == anc) return true;
  return false;
}

void add_free(LambdaNode* l, Var* v) {
  if (l->free_index(v) < 0) l->free.push_back(v);
}

// --- named let loops in the enclosing frame -----------------------------------
//
// (let name ((v init) ...) body) is a letrec of one lambda called once
// (front/forms.cpp). When name is only ever called, in tail position of its
// own body and with as many arguments as it has parameters, no closure is
// made and no call: the loop's parameters and locals become slots of the
// frame of the procedure around it, the entry stores the initial values
// into them, and each call of name stores its arguments and jumps back to
// the loop head (LOOP, a safe point, where the interpreter may enter the
// native code of a hot procedure). The loop's value is returned (a loop in
// tail position) or taken to the end of the loop. Not done in the lambda
// of a top-level form, which the native tier never compiles.

struct NamedLet {
  Var* var;
  LambdaNode* lam;
  CallNode* entry;
};

bool named_let_shape(LetrecNode* rec, NamedLet* out) {
  if (rec->vars.size() != 1 || !rec->body || rec->body->kind != NodeKind::Seq) return false;
  auto seq = static_cast<SeqNode*>(rec->body);
  if (seq->body.size() != 2 || seq->body[0]->kind != NodeKind::LocalSet || seq->body[1]->kind != NodeKind::Call)
    return false;
  auto set = static_cast<LocalSetNode*>(seq->body[0]);
  auto call = static_cast<CallNode*>(seq->body[1]);
  Var* v = rec->vars[0];
  if (set->var != v || !set->is_init || !set->value || set->value->kind != NodeKind::Lambda || v->assigned) return false;
  if (call->fn->kind != NodeKind::LocalRef || static_cast<LocalRefNode*>(call->fn)->var != v) return false;
  auto l = static_cast<LambdaNode*>(set->value);
  if (l->nopt || l->rest || !l->keywords.empty() || int(call->args.size()) != l->nreq) return false;
  for (Node* d : l->defaults)
    if (d) return false;
  *out = {v, l, call};
  return true;
}

bool only_tail_calls(Node* n, Var* v, int nreq, bool tail);

bool loop_in_frame(LetrecNode* rec, NamedLet* nl) {
  return named_let_shape(rec, nl) && only_tail_calls(nl->lam->body, nl->var, nl->lam->nreq, true);
}

// Whether every use of v in n is a call with nreq arguments in tail position
// of the loop's body (tail: n itself is).
bool only_tail_calls(Node* n, Var* v, int nreq, bool tail) {
  if (!n) return true;
  switch (n->kind) {
    case NodeKind::Const:
    case NodeKind::GlobalRef:
      return true;
    case NodeKind::LocalRef:
      return static_cast<LocalRefNode*>(n)->var != v;
    case NodeKind::LocalSet: {
      auto s = static_cast<LocalSetNode*>(n);
      return s->var != v && only_tail_calls(s->value, v, nreq, false);
    }
    case NodeKind::GlobalSet:
      return only_tail_calls(static_cast<GlobalSetNode*>(n)->value, v, nreq, false);
    case NodeKind::If: {
      auto i = static_cast<IfNode*>(n);
      return only_tail_calls(i->test, v, nreq, false) && only_tail_calls(i->then_, v, nreq, tail) &&
             only_tail_calls(i->else_, v, nreq, tail);
    }
    case NodeKind::Seq: {
      auto s = static_cast<SeqNode*>(n);
      for (size_t k = 0; k < s->body.size(); ++k)
        if (!only_tail_calls(s->body[k], v, nreq, tail && k + 1 == s->body.size())) return false;
      return true;
    }
    case NodeKind::Lambda: {
      auto l = static_cast<LambdaNode*>(n);
      for (Node* d : l->defaults)
        if (!only_tail_calls(d, v, nreq, false)) return false;
      return only_tail_calls(l->body, v, nreq, false);
    }
    case NodeKind::Call: {
      auto c = static_cast<CallNode*>(n);
      bool self = c->fn->kind == NodeKind::LocalRef && static_cast<LocalRefNode*>(c->fn)->var == v;
      if (self && (!tail || int(c->args.size()) != nreq)) return false;
      if (!self && !only_tail_calls(c->fn, v, nreq, false)) return false;
      for (Node* a : c->args)
        if (!only_tail_calls(a, v, nreq, false)) return false;
      return true;
    }
    case NodeKind::Let: {
      auto l = static_cast<LetNode*>(n);
      for (Node* i : l->inits)
        if (!only_tail_calls(i, v, nreq, false)) return false;
      return only_tail_calls(l->body, v, nreq, tail);
    }
    case NodeKind::Letrec: {
      auto r = static_cast<LetrecNode*>(n);
      NamedLet inner;
      if (loop_in_frame(r, &inner)) {
        // an inner loop run in the same frame: its body's tail positions are this one's
        for (Node* a : inner.entry->args)
          if (!only_tail_calls(a, v, nreq, false)) return false;
        return only_tail_calls(inner.lam->body, v, nreq, tail);
      }
      return only_tail_calls(r->body, v, nreq, tail);
    }
  }
  return false;
}

// Calls f on each node directly below n (a lambda's defaults and body too).
template <class F>
void each_child(Node* n, F&& f) {
  switch (n->kind) {
    case NodeKind::Const: case NodeKind::GlobalRef: case NodeKind::LocalRef:
      return;
    case NodeKind::LocalSet: f(static_cast<LocalSetNode*>(n)->value); return;
    case NodeKind::GlobalSet: f(static_cast<GlobalSetNode*>(n)->value); return;
    case NodeKind::If: {
      auto i = static_cast<IfNode*>(n);
      f(i->test);
      f(i->then_);
      f(i->else_);
      return;
    }
    case NodeKind::Seq:
      for (Node* b : static_cast<SeqNode*>(n)->body) f(b);
      return;
    case NodeKind::Lambda: {
      auto l = static_cast<LambdaNode*>(n);
      for (Node* d : l->defaults)
        if (d) f(d);
      f(l->body);
      return;
    }
    case NodeKind::Call: {
      auto c = static_cast<CallNode*>(n);
      f(c->fn);
      for (Node* a : c->args) f(a);
      return;
    }
    case NodeKind::Let: {
      auto l = static_cast<LetNode*>(n);
      for (Node* i : l->inits) f(i);
      f(l->body);
      return;
    }
    case NodeKind::Letrec: f(static_cast<LetrecNode*>(n)->body); return;
  }
}

// The variables that `from` owns (its parameters and the variables bound in
// its body outside nested lambdas) move to slots of `to`'s frame.
void move_declared(Node* n, LambdaNode* from, LambdaNode* to, int base) {
  if (!n || n->kind == NodeKind::Lambda) return;
  auto move = [&](Var* x) {
    if (x->owner != from) return;
    x->owner = to;
    x->slot += base;
  };
  if (n->kind == NodeKind::Let)
    for (Var* x : static_cast<LetNode*>(n)->vars) move(x);
  if (n->kind == NodeKind::Letrec)
    for (Var* x : static_cast<LetrecNode*>(n)->vars) move(x);
  each_child(n, [&](Node* c) { move_declared(c, from, to, base); });
}

// Pass 1: the named lets that run in the frame of `frame`, the procedure
// whose code n is part of.
void place_loops(Node* n, LambdaNode* frame) {
  if (!n) return;
  if (n->kind == NodeKind::Lambda) {
    auto l = static_cast<LambdaNode*>(n);
    each_child(l, [&](Node* c) { place_loops(c, l); });
    return;
  }
  NamedLet nl;
  if (n->kind == NodeKind::Letrec && !frame->toplevel && loop_in_frame(static_cast<LetrecNode*>(n), &nl)) {
    static_cast<LetrecNode*>(n)->loop = nl.lam;
    int base = frame->nslots;
    frame->nslots += nl.lam->nslots;
    for (Var* p : nl.lam->params) {
      p->owner = frame;
      p->slot += base;
    }
    move_declared(nl.lam->body, nl.lam, frame, base);
    for (Node* a : nl.entry->args) place_loops(a, frame);
    place_loops(nl.lam->body, frame);
    return;
  }
  each_child(n, [&](Node* c) { place_loops(c, frame); });
}

// Pass 2: which variables each lambda captures.
void note_use(Var* v, LambdaNode* cur) {
  if (v->owner == cur) return;
  if (v->self_valid() && v->self_lambda == cur) return;
  LambdaNode* stop = v->owner;
  if (v->self_valid() && is_ancestor(v->self_lambda, cur)) stop = v->self_lambda;
  else v->captured = true;
  for (LambdaNode* l = cur; l && l != stop; l = l->parent) add_free(l, v);
}

void scan(Node* n, LambdaNode* cur) {
  if (!n) return;
  switch (n->kind) {
    case NodeKind::Const:
    case NodeKind::GlobalRef:
      return;
    case NodeKind::LocalRef:
      note_use(static_cast<LocalRefNode*>(n)->var, cur);
      return;
    case NodeKind::LocalSet: {
      auto s = static_cast<LocalSetNode*>(n);
      note_use(s->var, cur);
      scan(s->value, cur);
      return;
    }
    case NodeKind::GlobalSet:
      scan(static_cast<GlobalSetNode*>(n)->value, cur);
      return;
    case NodeKind::If: {
      auto i = static_cast<IfNode*>(n);
      scan(i->test, cur);
      scan(i->then_, cur);
      scan(i->else_, cur);
      return;
    }
    case NodeKind::Seq:
      for (Node* b : static_cast<SeqNode*>(n)->body) scan(b, cur);
      return;
    case NodeKind::Lambda: {
      auto l = static_cast<LambdaNode*>(n);
      for (Node* d : l->defaults) scan(d, l);
      scan(l->body, l);
      // variables free in l but not owned by cur are free in cur too
      for (Var* v : l->free) note_use(v, cur);
      return;
    }
    case NodeKind::Call: {
      auto c = static_cast<CallNode*>(n);
      scan(c->fn, cur);
      for (Node* a : c->args) scan(a, cur);
      return;
    }
    case NodeKind::Let: {
      auto l = static_cast<LetNode*>(n);
      for (Node* i : l->inits) scan(i, cur);
      scan(l->body, cur);
      return;
    }
    case NodeKind::Letrec: {
      auto r = static_cast<LetrecNode*>(n);
      NamedLet nl;
      if (r->loop && named_let_shape(r, &nl)) {
        // the loop's body is code of cur
        for (Node* a : nl.entry->args) scan(a, cur);
        scan(nl.lam->body, cur);
        return;
      }
      scan(r->body, cur);
      return;
    }
  }
}

// Exit: the value leaves a loop run in the frame (see place_loops): it is
// taken to the end of the loop.
enum class Ctx { Effect, Value, Tail, Exit };

class Emitter {
 public:
  Emitter(Interp& I, LambdaNode* lam) : I(I), lam(lam), consts(I.heap) {}

  Value compile() {
    // prologue: defaults of optional and keyword parameters, then boxes
    for (size_t i = 0; i < lam->params.size(); ++i) {
      Node* d = lam->defaults[i];
      if (!d) continue;
      Var* v = lam->params[i];
      size_t at = code.size();
      emit(encode(OP_JUMP_IF_SUPPLIED, v->slot));
      code.push_back(0);
      gen(d, Ctx::Value);
      emit(encode(OP_LSET, v->slot));
      pop(1);
      code[at + 1] = uint32_t(int32_t(code.size() - (at + 2)));
    }
    for (Var* v : lam->params)
      if (v->boxed()) emit(encode(OP_LBOX, v->slot));
    if (lam->toplevel) {
      gen(lam->body, Ctx::Value);
      emit(encode(OP_RETURN));
      pop();
    } else {
      gen(lam->body, Ctx::Tail);
    }
    return finish();
  }

 private:
  void emit(uint32_t w) { code.push_back(w); }
  void push(int n = 1) {
    depth += n;
    if (depth > max_depth) max_depth = depth;
  }
  void pop(int n = 1) { depth -= n; }
  void mark(SrcLoc loc) {
    if (loc.known()) {
      srcmap.push_back(code.size());
      srcmap.push_back(loc.pack());
    }
  }
  uint32_t konst(Value v) {
    auto it = const_index.find(v.bits());
    if (it != const_index.end()) return it->second;
    uint32_t k = uint32_t(consts.size());
    consts.push_back(v);
    const_index.emplace(v.bits(), k);
    return k;
  }

  void push_const(Value v) {
    if (v.is_fixnum() && v.as_fixnum() >= -(1 << 22) && v.as_fixnum() < (1 << 22)) {
      emit(encode(OP_FIXNUM, int32_t(v.as_fixnum())));
    } else if (v == kTrue) {
      emit(encode(OP_TRUE));
    } else if (v == kFalse) {
      emit(encode(OP_FALSE));
    } else if (v == kNull) {
      emit(encode(OP_NIL));
    } else if (v == kVoid) {
      emit(encode(OP_VOID));
    } else {
      emit(encode(OP_CONST, int32_t(konst(v))));
    }
    push();
  }

  // Push the raw value of v (a box when v is boxed) as seen from lam.
  void push_var_raw(Var* v) {
    if (v->self_valid() && v->self_lambda == lam) {
      emit(encode(OP_SELF));
    } else if (v->owner == lam) {
      emit(encode(OP_LREF, v->slot));
    } else {
      emit(encode(OP_FREF, lam->free_index(v)));
    }
    push();
  }

  void ref(Var* v) {
    if (v->self_valid() && v->self_lambda == lam) {
      emit(encode(OP_SELF));
    } else if (v->owner == lam) {
      if (v->boxed()) {
        if (v->letrec) {
          emit(encode(OP_LREF_UNBOX_CHECK, v->slot));
          emit(konst(identifier_name(v)));
        } else {
          emit(encode(OP_LREF_UNBOX, v->slot));
        }
      } else if (v->letrec) {
        emit(encode(OP_LREF_CHECK, v->slot));
        emit(konst(identifier_name(v)));
      } else {
        emit(encode(OP_LREF, v->slot));
      }
    } else {
      int idx = lam->free_index(v);
      if (v->boxed() && !captured_as_self(v)) {
        if (v->letrec) {
          emit(encode(OP_FREF_UNBOX_CHECK, idx));
          emit(konst(identifier_name(v)));
        } else {
          emit(encode(OP_FREF_UNBOX, idx));
        }
      } else {
        emit(encode(OP_FREF, idx));
      }
    }
    push();
  }

  static Value identifier_name(Var* v) { return identifier_symbol(v->name); }

  // Inside its own lambda a self variable is the running procedure (OP_SELF),
  // so every lambda nested in it captures that closure itself, never the box
  // that other references use when the variable is also captured elsewhere.
  bool captured_as_self(Var* v) const { return v->self_valid() && is_ancestor(v->self_lambda, lam); }

  void done(Ctx ctx) {
    // the node left one value on the stack
    if (ctx == Ctx::Effect) {
      emit(encode(OP_POP));
      pop();
    } else if (ctx == Ctx::Tail) {
      emit(encode(OP_RETURN));
      pop();
    } else if (ctx == Ctx::Exit) {
      exits_.back().push_back(code.size());
      emit(encode(OP_JUMP));
      pop();
    }
  }

  std::string where_of(Node* n) {
    std::string w = I.format_srcloc(n->loc);
    return w.empty() ? w : w + ": ";
  }

  void gen(Node* n, Ctx ctx) {
    if (__builtin_expect(I.native_stack_low(), 0))
      throw_exn(I, ExnKind::Syntax, where_of(n) + "compile: expression nested too deeply (the C++ stack is nearly used up)");
    switch (n->kind) {
      case NodeKind::Const: {
        if (ctx == Ctx::Effect) return;
        push_const(static_cast<ConstNode*>(n)->value);
        done(ctx);
        return;
      }
      case NodeKind::LocalRef:
        if (ctx == Ctx::Effect) return;
        ref(static_cast<LocalRefNode*>(n)->var);
        done(ctx);
        return;
      case NodeKind::GlobalRef:
        emit(encode(OP_GREF, int32_t(konst(static_cast<GlobalRefNode*>(n)->cell))));
        push();
        done(ctx);
        return;
      case NodeKind::LocalSet: {
        auto s = static_cast<LocalSetNode*>(n);
        gen(s->value, Ctx::Value);
        Var* v = s->var;
        if (v->owner == lam) {
          emit(encode(v->boxed() ? OP_LSET_BOX : OP_LSET, v->slot));
        } else {
          emit(encode(OP_FSET_BOX, lam->free_index(v)));
        }
        pop();
        if (ctx != Ctx::Effect) {
          push_const(kVoid);
          done(ctx);
        }
        return;
      }
      case NodeKind::GlobalSet: {
        auto s = static_cast<GlobalSetNode*>(n);
        gen(s->value, Ctx::Value);
        mark(s->loc);
        emit(encode(s->define ? OP_GDEF : OP_GSET, int32_t(konst(s->cell))));
        pop();
        if (ctx != Ctx::Effect) {
          push_const(kVoid);
          done(ctx);
        }
        return;
      }
      case NodeKind::If: {
        auto i = static_cast<IfNode*>(n);
        std::vector<size_t> to_else;
        branch(i->test, false, to_else);
        int d0 = depth;
        gen(i->then_, ctx);
        if (ctx == Ctx::Tail || ctx == Ctx::Exit) {
          for (size_t j : to_else) patch(j);
          depth = d0;
          gen(i->else_, ctx);
        } else {
          size_t je = code.size();
          emit(encode(OP_JUMP));
          for (size_t j : to_else) patch(j);
          depth = d0;
          gen(i->else_, ctx);
          patch(je);
        }
        return;
      }
      case NodeKind::Seq: {
        auto s = static_cast<SeqNode*>(n);
        for (size_t k = 0; k + 1 < s->body.size(); ++k) gen(s->body[k], Ctx::Effect);
        if (s->body.empty()) {
          if (ctx != Ctx::Effect) {
            push_const(kVoid);
            done(ctx);
          }
        } else {
          gen(s->body.back(), ctx);
        }
        return;
      }
      case NodeKind::Lambda: {
        auto l = static_cast<LambdaNode*>(n);
        Emitter child(I, l);
        Value code_obj = child.compile();
        if (l->free.empty()) {
          // no free variables: one closure serves every evaluation
          Generic* c = I.heap.make_generic(Type::Closure, 1, 0);
          c->vals[0] = code_obj;
          if (ctx == Ctx::Effect) return;
          push_const(Value::object(c));
          done(ctx);
          return;
        }
        for (Var* v : l->free) push_var_raw(v);
        emit(encode(OP_CLOSURE, int32_t(konst(code_obj))));
        emit(uint32_t(l->free.size()));
        pop(int(l->free.size()));
        push();
        done(ctx);
        return;
      }
      case NodeKind::Call: {
        auto c = static_cast<CallNode*>(n);
        int argc = int(c->args.size());
        if (c->fn->kind == NodeKind::GlobalRef) {
          Value cell = static_cast<GlobalRefNode*>(c->fn)->cell;
          Value folded;
          if (fold_constructor(cell, c, &folded)) {
            if (ctx == Ctx::Effect) return;
            push_const(folded);
            done(ctx);
            return;
          }
          Op op = Op(I.compiler().inline_op_for(cell, argc));
          if (op != OP_NOP) {
            for (Node* a : c->args) gen(a, Ctx::Value);
            // room for the procedure slot if the instruction falls back to a call
            if (depth + 1 > max_depth) max_depth = depth + 1;
            mark(c->loc);
            emit(encode(op, int32_t(konst(cell))));
            pop(argc);
            push();
            done(ctx);
            return;
          }
        }
        if (c->fn->kind == NodeKind::GlobalRef && inline_call(c, ctx)) return;
        if (c->fn->kind == NodeKind::LocalRef) {
          Var* v = static_cast<LocalRefNode*>(c->fn)->var;
          for (size_t k = loops_.size(); k-- > 0;) {
            if (loops_[k].var != v) continue;
            // the next round of a loop run in this frame
            for (Node* a : c->args) gen(a, Ctx::Value);
            const std::vector<Var*>& ps = loops_[k].lam->params;
            for (size_t i = ps.size(); i-- > 0;) {
              emit(encode(OP_LSET, ps[i]->slot));
              pop();
            }
            mark(c->loc);
            emit(encode(OP_LOOP, int32_t(loops_[k].head) - int32_t(code.size() + 1)));
            return;
          }
        }
        if (ctx == Ctx::Tail && c->fn->kind == NodeKind::LocalRef) {
          // a tail call of the running procedure itself: a loop
          Var* v = static_cast<LocalRefNode*>(c->fn)->var;
          if (v->self_valid() && v->self_lambda == lam && lam->nopt == 0 && !lam->rest && lam->keywords.empty() &&
              argc == lam->nreq) {
            for (Node* a : c->args) gen(a, Ctx::Value);
            mark(c->loc);
            emit(encode(OP_SELF_TCALL, argc));
            pop(argc);
            return;
          }
        }
        gen(c->fn, Ctx::Value);
        for (Node* a : c->args) gen(a, Ctx::Value);
        mark(c->loc);
        emit(encode(ctx == Ctx::Tail ? OP_TCALL : OP_CALL, argc));
        pop(argc + 1);
        if (ctx == Ctx::Tail) return;
        push();
        if (ctx != Ctx::Value) done(ctx);
        return;
      }
      case NodeKind::Let: {
        auto l = static_cast<LetNode*>(n);
        bind_let(l);
        gen(l->body, ctx);
        return;
      }
      case NodeKind::Letrec: {
        auto l = static_cast<LetrecNode*>(n);
        NamedLet nl;
        if (l->loop && named_let_shape(l, &nl)) {
          gen_loop(nl, ctx);
          return;
        }
        for (Var* v : l->vars) {
          push_const(kUndefined);
          emit(encode(OP_LSET, v->slot));
          pop();
          if (v->boxed()) emit(encode(OP_LBOX, v->slot));
        }
        gen(l->body, ctx);
        return;
      }
    }
  }

  void bind_let(LetNode* l) {
    // inits first (they cannot see the new variables), then store
    for (Node* i : l->inits) gen(i, Ctx::Value);
    for (size_t k = l->vars.size(); k-- > 0;) {
      emit(encode(OP_LSET, l->vars[k]->slot));
      pop();
    }
    for (Var* v : l->vars)
      if (v->boxed()) emit(encode(OP_LBOX, v->slot));
  }

  // The test of an if: code that jumps when the truth of n is jump_if (the
  // jumps, to be patched, are added to `jumps`) and falls through
  // otherwise. and, or and nested ifs become branches, so that a
  // comparison is followed by its jump (which the native tier fuses)
  // rather than making a boolean to test again.
  static bool truthy_const(Node* n, bool* truth) {
    if (n->kind != NodeKind::Const) return false;
    *truth = static_cast<ConstNode*>(n)->value.is_true();
    return true;
  }
  // (let ((t e)) (if t t rest)), as `or` expands: e, else rest.
  static bool or_pattern(Node* n, Node** first, Node** rest) {
    if (n->kind != NodeKind::Let) return false;
    auto l = static_cast<LetNode*>(n);
    if (l->vars.size() != 1 || l->vars[0]->boxed() || l->body->kind != NodeKind::If) return false;
    auto i = static_cast<IfNode*>(l->body);
    auto is_t = [&](Node* x) {
      return x->kind == NodeKind::LocalRef && static_cast<LocalRefNode*>(x)->var == l->vars[0];
    };
    if (!is_t(i->test) || !is_t(i->then_)) return false;
    *first = l->inits[0];
    *rest = i->else_;
    return true;
  }
  void branch(Node* n, bool jump_if, std::vector<size_t>& jumps) {
    bool truth;
    Node *first, *rest;
    if (truthy_const(n, &truth)) {
      if (truth == jump_if) {
        jumps.push_back(code.size());
        emit(encode(OP_JUMP));
      }
      return;
    }
    if (or_pattern(n, &first, &rest)) {
      if (jump_if) {
        branch(first, true, jumps);
        branch(rest, true, jumps);
      } else {
        std::vector<size_t> to_true;
        branch(first, true, to_true);
        branch(rest, false, jumps);
        for (size_t j : to_true) patch(j);
      }
      return;
    }
    if (n->kind == NodeKind::If) {
      auto i = static_cast<IfNode*>(n);
      if (truthy_const(i->else_, &truth) && truth == jump_if && !jump_if) {
        // (and c t)
        branch(i->test, false, jumps);
        branch(i->then_, false, jumps);
        return;
      }
      if (truthy_const(i->then_, &truth)) {
        // (if c k e): when c holds, the constant decides
        if (truth == jump_if) {
          branch(i->test, true, jumps);
          branch(i->else_, jump_if, jumps);
        } else {
          std::vector<size_t> to_join;
          branch(i->test, true, to_join);
          branch(i->else_, jump_if, jumps);
          for (size_t j : to_join) patch(j);
        }
        return;
      }
      std::vector<size_t> to_else;
      branch(i->test, false, to_else);
      branch(i->then_, jump_if, jumps);
      if (truthy_const(i->else_, &truth) && truth != jump_if) {
        for (size_t j : to_else) patch(j);
        return;
      }
      size_t skip = code.size();
      emit(encode(OP_JUMP));
      for (size_t j : to_else) patch(j);
      branch(i->else_, jump_if, jumps);
      patch(skip);
      return;
    }
    if (n->kind == NodeKind::Let) {
      auto l = static_cast<LetNode*>(n);
      bind_let(l);
      branch(l->body, jump_if, jumps);
      return;
    }
    if (n->kind == NodeKind::Seq && !static_cast<SeqNode*>(n)->body.empty()) {
      auto s = static_cast<SeqNode*>(n);
      for (size_t k = 0; k + 1 < s->body.size(); ++k) gen(s->body[k], Ctx::Effect);
      branch(s->body.back(), jump_if, jumps);
      return;
    }
    gen(n, Ctx::Value);
    jumps.push_back(code.size());
    emit(encode(jump_if ? OP_JUMPT : OP_JUMPF));
    pop();
  }

  // The value of a node known at compile time: a constant, or a closure
  // over no variables (built now).
  bool static_value(Node* n, Value* out) {
    if (n->kind == NodeKind::Const) {
      *out = static_cast<ConstNode*>(n)->value;
      return true;
    }
    if (n->kind == NodeKind::Lambda) {
      auto l = static_cast<LambdaNode*>(n);
      if (!l->free.empty()) return false;
      Emitter child(I, l);
      Value code_obj = child.compile();
      Generic* c = I.heap.make_generic(Type::Closure, 1, 0);
      c->vals[0] = code_obj;
      *out = Value::object(c);
      return true;
    }
    return false;
  }

  // A call of a foldable constructor (kPrimFoldable) on static arguments is
  // evaluated once, now.
  bool fold_constructor(Value cell, CallNode* c, Value* out) {
    Value f = cell_value(cell);
    if (!is_primitive(f)) return false;
    auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw());
    if (!(info->flags & kPrimFoldable)) return false;
    int argc = int(c->args.size());
    if (argc < info->min_args || (info->max_args >= 0 && argc > info->max_args)) return false;
    RootedValues args(I.heap);
    for (Node* a : c->args) {
      Value v;
      if (!static_value(a, &v)) return false;
      args.push_back(v);
    }
    *out = I.apply(f, args.vec().data(), argc);
    consts_keep(*out);
    return true;
  }
  void consts_keep(Value v) { konst(v); }

  void patch(size_t at) {
    int32_t off = int32_t(code.size() - (at + 1));
    code[at] = encode(insn_op(code[at]), off);
  }

  bool inline_call(CallNode* c, Ctx ctx);

  // A named let run in this frame (see place_loops).
  void gen_loop(const NamedLet& nl, Ctx ctx) {
    for (Node* a : nl.entry->args) gen(a, Ctx::Value);
    const std::vector<Var*>& ps = nl.lam->params;
    for (size_t i = ps.size(); i-- > 0;) {
      emit(encode(OP_LSET, ps[i]->slot));
      pop();
    }
    size_t head = code.size();
    for (Var* p : ps)
      if (p->boxed()) emit(encode(OP_LBOX, p->slot));
    loops_.push_back({nl.var, nl.lam, head});
    // in tail position the loop's value is returned; an inner loop in tail
    // position of an outer loop's body leaves by the outer loop's end
    bool own_end = ctx == Ctx::Value || ctx == Ctx::Effect;
    if (own_end) exits_.emplace_back();
    int d0 = depth;
    gen(nl.lam->body, own_end ? Ctx::Exit : ctx);
    loops_.pop_back();
    if (!own_end) return;
    for (size_t j : exits_.back()) patch(j);
    exits_.pop_back();
    depth = d0;
    push();
    if (ctx == Ctx::Effect) {
      emit(encode(OP_POP));
      pop();
    }
  }
  struct LoopInFrame {
    Var* var;
    LambdaNode* lam;
    size_t head;
  };
  std::vector<LoopInFrame> loops_;
  std::vector<std::vector<size_t>> exits_;  // per loop with its own end: the JUMPs to it
  const CodeInfo* inlinable(Value f, int argc);

  Value finish();

  Interp& I;
  LambdaNode* lam;
  std::vector<uint32_t> code;
  RootedValues consts;
  std::unordered_map<uint64_t, uint32_t> const_index;
  std::vector<uint64_t> srcmap;
  int depth = 0;
  int max_depth = 0;
  // The frame slots that inlined bodies use (see inline_call): from
  // lam->nslots, as many as the largest inlined frame needs.
  int inline_slots = 0;
  size_t inline_words = 0;
};

// --- inline expansion of calls to small global procedures ---------------------
//
// A call (f a ...) of a global that holds, when the caller is compiled, a
// small closure over no variables becomes
//
//   GREF f; a ...; GUARD_CALLEE n K[closure] -> call
//   LSET the arguments into the inlined frame's slots; POP
//   the closure's own bytecode, its slots moved to the caller's inline region
//   call: CALL n (TCALL n in tail position)
//
// In tail position the body keeps its RETURNs and tail calls (the caller's
// frame is the one they return from or replace); elsewhere a RETURN jumps to
// the end and a tail call becomes a call followed by that jump, which holds
// no more frames than the original call did. If f is later given another
// value the guard fails and the call is made. Bodies from the embedded
// libraries keep the call site's location for their errors (as a library
// frame is left out of an error's location); others keep their own.
// Every inlined site shares one region of slots: a site's slots are live
// from its LSETs to its end, and no other site starts in between (the
// arguments, which may hold sites, are evaluated before the LSETs; the
// inlined bytecode's own sites are inside its copied frame).

constexpr uint32_t kInlineMaxWords = 64;     // the largest body inlined
constexpr size_t kInlineBudgetWords = 640;   // inlined words per procedure
constexpr uint32_t kInlineMaxSlots = 24;     // the largest frame inlined

const CodeInfo* Emitter::inlinable(Value f, int argc) {
  if (lam->toplevel || !is_closure(f) || as_generic(f)->nvals != 1) return nullptr;
  const CodeInfo* ci = code_info(closure_code(f));
  if (!ci->simple || int(ci->nreq) != argc || ci->ninsns > kInlineMaxWords || ci->frame_slots > kInlineMaxSlots + 2 ||
      inline_words + ci->ninsns > kInlineBudgetWords)
    return nullptr;
  for (uint32_t pc = 0; pc < ci->ninsns;) {
    Op op = insn_op(ci->insns[pc]);
    if (op >= OP_COUNT) return nullptr;
    switch (op) {
      case OP_FREF: case OP_FREF_UNBOX: case OP_FREF_UNBOX_CHECK: case OP_FSET_BOX:
      case OP_SELF_TCALL: case OP_JUMP_IF_SUPPLIED: case OP_GDEF: case OP_P_HALT:
        return nullptr;
      default:
        break;
    }
    pc += 1 + uint32_t(op_info(op).extra);
  }
  return ci;
}

bool Emitter::inline_call(CallNode* c, Ctx ctx) {
  Value f = cell_value(static_cast<GlobalRefNode*>(c->fn)->cell);
  int argc = int(c->args.size());
  const CodeInfo* ci = inlinable(f, argc);
  if (!ci) return false;
  bool tail = ctx == Ctx::Tail;
  const uint32_t* in = ci->insns;
  uint32_t n = ci->ninsns;
  // where each instruction of the body goes (a non-tail TCALL takes a word more)
  std::vector<uint32_t> at(n + 1, 0);
  uint32_t len = 0;
  for (uint32_t pc = 0; pc < n;) {
    Op op = insn_op(in[pc]);
    uint32_t w = 1 + uint32_t(op_info(op).extra);
    for (uint32_t k = 0; k < w; ++k) at[pc + k] = len + k;
    len += w + (op == OP_TCALL && !tail ? 1 : 0);
    pc += w;
  }
  at[n] = len;
  inline_words += n;
  int np = int(ci->nparams);
  int base = lam->nslots;
  if (int(ci->frame_slots) - 2 > inline_slots) inline_slots = int(ci->frame_slots) - 2;
  auto slot_of = [&](uint32_t s) { return int32_t(base + (int(s) < np ? int(s) : int(s) - 2)); };
  Value closure = f;
  konst(closure);

  int d0 = depth;
  gen(c->fn, Ctx::Value);
  for (Node* a : c->args) gen(a, Ctx::Value);
  mark(c->loc);
  size_t guard = code.size();
  emit(encode(OP_GUARD_CALLEE, argc));
  emit(konst(closure));
  emit(0);
  for (int i = argc; i-- > 0;) emit(encode(OP_LSET, slot_of(uint32_t(i))));
  emit(encode(OP_POP));
  // the body runs on the operand stack from depth d0
  if (d0 + int(ci->max_stack) > max_depth) max_depth = d0 + int(ci->max_stack);
  size_t body = code.size();
  bool own_locations = ci->nsrcmap && I.format_srcloc(ci->loc).rfind("ergo/", 0) != 0;
  uint32_t next_mark = 0;
  std::vector<size_t> to_end;  // JUMPs to the end of the expansion
  for (uint32_t pc = 0; pc < n;) {
    uint32_t word = in[pc];
    Op op = insn_op(word);
    uint32_t w = 1 + uint32_t(op_info(op).extra);
    if (own_locations) {
      for (; next_mark < ci->nsrcmap && ci->srcmap[2 * next_mark] <= pc; ++next_mark) {
        srcmap.push_back(body + at[ci->srcmap[2 * next_mark]]);
        srcmap.push_back(ci->srcmap[2 * next_mark + 1]);
      }
    }
    auto jump_to = [&](int32_t rel) {  // a relative offset of the body, moved
      uint32_t target = uint32_t(int32_t(pc + w) + rel);
      return int32_t(at[target]) - int32_t(at[pc] + w);
    };
    int32_t a = insn_a(word);
    uint32_t ua = insn_ua(word);
    switch (op) {
      case OP_LREF: case OP_LREF_UNBOX: case OP_LSET: case OP_LSET_BOX: case OP_LBOX:
        emit(encode(op, slot_of(ua)));
        break;
      case OP_LREF_CHECK: case OP_LREF_UNBOX_CHECK:
        emit(encode(op, slot_of(ua)));
        emit(konst(ci->consts[in[pc + 1]]));
        break;
      case OP_CONST: case OP_GREF: case OP_GSET:
        emit(encode(op, int32_t(konst(ci->consts[ua]))));
        break;
      case OP_CLOSURE:
        emit(encode(op, int32_t(konst(ci->consts[ua]))));
        emit(in[pc + 1]);
        break;
      case OP_SELF:
        emit(encode(OP_CONST, int32_t(konst(closure))));
        break;
      case OP_JUMP: case OP_JUMPF: case OP_JUMPT: case OP_JUMPF_KEEP: case OP_JUMPT_KEEP: case OP_LOOP:
        emit(encode(op, jump_to(a)));
        break;
      case OP_GUARD_CALLEE:
        emit(word);
        emit(konst(ci->consts[in[pc + 1]]));
        emit(uint32_t(jump_to(int32_t(in[pc + 2]))));
        break;
      case OP_RETURN:
        if (tail) {
          emit(word);
        } else {
          to_end.push_back(code.size());
          emit(encode(OP_JUMP));
        }
        break;
      case OP_TCALL:
        if (tail) {
          emit(word);
        } else {
          emit(encode(OP_CALL, a));
          to_end.push_back(code.size());
          emit(encode(OP_JUMP));
        }
        break;
      default:
        if (op >= OP_P_CAR && op < OP_P_HALT) {
          emit(encode(op, int32_t(konst(ci->consts[ua]))));
        } else {
          for (uint32_t k = 0; k < w; ++k) emit(in[pc + k]);
        }
        break;
    }
    pc += w;
  }
  // the call, when the guard fails
  code[guard + 2] = uint32_t(int32_t(code.size() - (guard + 3)));
  depth = d0 + argc + 1;
  mark(c->loc);
  emit(encode(tail ? OP_TCALL : OP_CALL, argc));
  depth = d0;
  if (tail) return true;
  for (size_t j : to_end) patch(j);
  push();
  if (ctx != Ctx::Value) done(ctx);
  return true;
}

Value Emitter::finish() {
  Heap& h = I.heap;
  Generic* insns = h.make_generic(Type::Bytes, 0, uint32_t(code.size() * 4));
  // (an empty vector's data() may be null, which memcpy must not be given)
  if (!code.empty()) std::memcpy(insns->raw(), code.data(), code.size() * 4);
  Generic* cv = h.make_generic(Type::Vector, uint32_t(consts.size()), 0);
  for (size_t i = 0; i < consts.size(); ++i) cv->vals[i] = consts[i];
  Generic* sm = h.make_generic(Type::Bytes, 0, uint32_t(srcmap.size() * 8));
  if (!srcmap.empty()) std::memcpy(sm->raw(), srcmap.data(), srcmap.size() * 8);
  Generic* kws = h.make_generic(Type::Vector, uint32_t(lam->keywords.size()), 0);
  Generic* req = h.make_generic(Type::Vector, uint32_t(lam->keywords.size()), 0);
  for (size_t i = 0; i < lam->keywords.size(); ++i) {
    kws->vals[i] = lam->keywords[i];
    req->vals[i] = Value::boolean(lam->key_required[i]);
  }
  // An anonymous lambda read from a file is named by its location, as
  // Racket names it: #<procedure:.../file.scm:12:2>.
  Value name = lam->name.is_object() ? lam->name : kFalse;
  if (name.is_false()) {
    std::string where = source_location_name(I, lam->loc);
    if (!where.empty()) name = I.intern(where);
  }
  Generic* c = h.make_generic(Type::Code, kCodeValCount, sizeof(CodeInfo));
  c->vals[kCodeName] = name;
  c->vals[kCodeConsts] = Value::object(cv);
  c->vals[kCodeInsns] = Value::object(insns);
  c->vals[kCodeSrcmap] = Value::object(sm);
  c->vals[kCodeKeywords] = Value::object(kws);
  c->vals[kCodeKeyRequired] = Value::object(req);
  auto* ci = reinterpret_cast<CodeInfo*>(c->raw());
  ci->insns = reinterpret_cast<const uint32_t*>(insns->raw());
  ci->ninsns = uint32_t(code.size());
  ci->consts = cv->vals;
  ci->nconsts = uint32_t(consts.size());
  ci->srcmap = reinterpret_cast<const uint64_t*>(sm->raw());
  ci->nsrcmap = uint32_t(srcmap.size() / 2);
  ci->nreq = uint16_t(lam->nreq);
  ci->nopt = uint16_t(lam->nopt);
  ci->nkeys = uint16_t(lam->keywords.size());
  ci->rest = lam->rest;
  ci->simple = lam->nopt == 0 && !lam->rest && lam->keywords.empty();
  ci->nparams = uint32_t(lam->params.size());
  ci->frame_slots = uint32_t(lam->nslots + inline_slots);
  ci->max_stack = uint32_t(max_depth + 4);
  ci->nfree = uint32_t(lam->free.size());
  ci->loc = lam->loc;
  ci->native_loops = nullptr;
  return Value::object(c);
}

}  // namespace

Value generate_code(Interp& I, LambdaNode* top) {
  place_loops(top, top);
  scan(top, top);
  Emitter e(I, top);
  return e.compile();
}

}  // namespace ergo
