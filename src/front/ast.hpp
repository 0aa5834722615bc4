// ast.hpp — the core tree that analysis produces and code generation consumes.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <deque>
#include <new>
#include <memory>
#include <vector>

#include "core/heap.hpp"

namespace ergo {

struct LambdaNode;

// A lexical variable. Its storage is decided after analysis:
//  * slot in the frame of its owner lambda;
//  * boxed when it is assigned by set! (a re-entered continuation copies
//    the frames of the stack back, so a variable that changes must live
//    outside them: then the continuation sees its current value, as in
//    Racket), or when it is captured by a closure and bound by
//    letrec/internal define (it may change after capture);
//  * a letrec variable bound directly to a lambda and never assigned is read
//    inside that lambda as the running procedure itself (SELF), without
//    capture.
struct Var {
  Value name;  // symbol or Alias
  LambdaNode* owner = nullptr;
  int slot = -1;
  bool captured = false;
  bool assigned = false;   // by set!
  bool letrec = false;     // may be read before initialisation
  LambdaNode* self_lambda = nullptr;
  bool boxed() const { return assigned || (captured && letrec); }
  bool self_valid() const { return self_lambda && !assigned; }
};

enum class NodeKind { Const, LocalRef, GlobalRef, LocalSet, GlobalSet, If, Seq, Lambda, Call, Let, Letrec };

struct Node {
  explicit Node(NodeKind k) : kind(k) {}
  virtual ~Node() = default;
  NodeKind kind;
  SrcLoc loc;
};

struct ConstNode : Node {
  explicit ConstNode(Value v) : Node(NodeKind::Const), value(v) {}
  Value value;  // kept alive by the compilation's RootedValues
};

struct LocalRefNode : Node {
  explicit LocalRefNode(Var* v) : Node(NodeKind::LocalRef), var(v) {}
  Var* var;
};

struct GlobalRefNode : Node {
  explicit GlobalRefNode(Value c) : Node(NodeKind::GlobalRef), cell(c) {}
  Value cell;
};

struct LocalSetNode : Node {
  LocalSetNode(Var* v, Node* val, bool init) : Node(NodeKind::LocalSet), var(v), value(val), is_init(init) {}
  Var* var;
  Node* value;
  bool is_init;  // initialisation of a letrec variable, not a set!
};

struct GlobalSetNode : Node {
  GlobalSetNode(Value c, Node* val, bool def) : Node(NodeKind::GlobalSet), cell(c), value(val), define(def) {}
  Value cell;
  Node* value;
  bool define;
};

struct IfNode : Node {
  IfNode(Node* c, Node* t, Node* e) : Node(NodeKind::If), test(c), then_(t), else_(e) {}
  Node* test;
  Node* then_;
  Node* else_;
};

struct SeqNode : Node {
  SeqNode() : Node(NodeKind::Seq) {}
  std::vector<Node*> body;
};

struct LambdaNode : Node {
  LambdaNode() : Node(NodeKind::Lambda) {}
  LambdaNode* parent = nullptr;
  // The lambda around a top-level form: its body is not in tail position,
  // so its frame stays while the form runs and errors name the form's line.
  bool toplevel = false;
  std::vector<Var*> params;       // slot order: required, optional, rest, keywords
  std::vector<Node*> defaults;    // per param: default expression or null
  int nreq = 0;
  int nopt = 0;
  bool rest = false;
  std::vector<Value> keywords;    // keyword of each keyword param
  std::vector<bool> key_required;
  Node* body = nullptr;
  Value name;                     // symbol, or empty
  std::vector<Var*> free;         // captured variables, in closure order
  int nslots = 0;                 // all variable slots (params first)
  int free_index(Var* v) const {
    for (size_t i = 0; i < free.size(); ++i)
      if (free[i] == v) return int(i);
    return -1;
  }
};

struct CallNode : Node {
  CallNode() : Node(NodeKind::Call) {}
  Node* fn = nullptr;
  std::vector<Node*> args;
};

// let: inits are evaluated outside the new scope, then bound.
struct LetNode : Node {
  LetNode() : Node(NodeKind::Let) {}
  std::vector<Var*> vars;
  std::vector<Node*> inits;
  Node* body = nullptr;
};

// letrec* / internal definitions: every var starts undefined; the body
// (usually a Seq of LocalSet inits and expressions) initialises them.
struct LetrecNode : Node {
  LetrecNode() : Node(NodeKind::Letrec) {}
  std::vector<Var*> vars;
  Node* body = nullptr;
  // A named let that code generation runs in the frame of the enclosing
  // procedure (front/codegen.cpp): the loop's lambda, never made a closure.
  LambdaNode* loop = nullptr;
};

// Owns every node and variable of one compilation.
class AstArena {
 public:
  AstArena() = default;
  AstArena(const AstArena&) = delete;
  AstArena& operator=(const AstArena&) = delete;
  ~AstArena() {
    for (size_t i = nodes_.size(); i-- > 0;) nodes_[i]->~Node();
    for (char* c : chunks_) std::free(c);
  }
  template <class T, class... A>
  T* make(A&&... a) {
    static_assert(alignof(T) <= alignof(std::max_align_t));
    T* p = new (allocate(sizeof(T))) T(std::forward<A>(a)...);
    nodes_.push_back(p);
    return p;
  }
  Var* var(Value name) {
    vars_.emplace_back();
    vars_.back().name = name;
    return &vars_.back();
  }

 private:
  // Nodes are carved from chunks (one malloc per kChunk bytes rather than
  // one per node: the library's thousands of nodes are made and freed at
  // every start); nodes_ lists them for their destructors.
  static constexpr size_t kChunk = 16384;
  void* allocate(size_t bytes) {
    bytes = (bytes + alignof(std::max_align_t) - 1) & ~(alignof(std::max_align_t) - 1);
    if (bytes > size_t(end_ - next_)) {
      size_t n = bytes > kChunk ? bytes : kChunk;
      char* c = static_cast<char*>(std::malloc(n));
      if (!c) throw std::bad_alloc();
      chunks_.push_back(c);
      next_ = c;
      end_ = c + n;
    }
    void* p = next_;
    next_ += bytes;
    return p;
  }
  std::vector<Node*> nodes_;
  std::vector<char*> chunks_;
  char* next_ = nullptr;
  char* end_ = nullptr;
  std::deque<Var> vars_;
};

}  // namespace ergo
