// x64_compiler.cpp — bytecode to x86-64: a virtual operand stack per basic block, inline fast paths, native calls.
#include "front/compiler.hpp"
#include "jit/x64_compiler.hpp"

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/code.hpp"
#include "jit/bytecode_shape.hpp"
#include "jit/native_helpers.hpp"
#include "jit/x64_abi.hpp"
#include "front/opcodes.hpp"

namespace ergo {

namespace {

using namespace asmjit;
using namespace ergo::x64;

// Object layouts (core/object.hpp, core/code.hpp).
constexpr int kValsOffset = 16;  // Generic: header, nvals, nraw, then vals
constexpr int kCarOffset = 8;
constexpr int kCdrOffset = 16;
constexpr int kFlonumOffset = 8;
constexpr int kCodeInfoOffset = kValsOffset + int(kCodeValCount * sizeof(Value));
constexpr int kNativeEntryOffset = kCodeInfoOffset + int(offsetof(CodeInfo, native_entry));
constexpr int kClosureFreeOffset = kValsOffset + 8;
constexpr int kLoggedByte = 1;          // kLogged is bit 8: bit 0 of header byte 1
constexpr int kVectorImmutableBit = 3;  // kFlagA is bit 11: bit 3 of header byte 1

constexpr uint8_t type_byte(Type t) { return uint8_t(t); }
constexpr int32_t imm_bits(Value v) { return int32_t(v.bits()); }  // the immediates all fit in 8 bits

#define CTX(field) x86::ptr(kCtx, int32_t(offsetof(NativeContext, field)))

// A fixnum as a 32-bit immediate of tagged arithmetic, when it fits.
bool fits_i32(int64_t v) { return v >= INT32_MIN && v <= INT32_MAX; }

// Where the value of a stack operand is while its block runs.
struct Operand {
  enum Kind : uint8_t { kMem, kImm, kLocal, kReg };
  Kind kind = kMem;
  int8_t reg = -1;     // kReg: index into kOperandRegs
  int32_t slot = 0;    // kLocal: the frame slot (the value of fp[slot], not yet read)
  uint64_t imm = 0;    // kImm: the bits
  // What the compiler knows of the value: the closure in a global at
  // compile time (GREF of a procedure), or the running closure (SELF).
  Value known;
  bool is_self = false;
};

using Snapshot = std::vector<Operand>;

class X64Compiler {
 public:
  X64Compiler(Interp& I, CodeArena& arena, const X64Stubs& stubs, AppendOnlyRoots& pinned, Value code)
      : I(I), arena_(arena), stubs_(stubs), pinned_(pinned), code_(code), ci_(code_info(code)),
        for_seq_(I.builtin("%for-seq")) {}

  bool run(std::string* why);

 private:
  // --- memory operands ---
  x86::Mem slot(int k) const { return x86::qword_ptr(kFp, (fs_ + k) * 8); }
  x86::Mem local(int s) const { return x86::qword_ptr(kFp, s * 8); }
  const x86::Gp& reg(const Operand& o) const { return kOperandRegs[o.reg]; }

  // --- the virtual operand stack ---
  void mov_imm(const x86::Gp& dst, uint64_t v) {
    if (v == 0) a_.xor_(dst.r32(), dst.r32());
    else a_.mov(dst, v);
  }
  void load(const x86::Gp& dst, const Operand& o, int k) {
    switch (o.kind) {
      case Operand::kMem: a_.mov(dst, slot(k)); break;
      case Operand::kImm: mov_imm(dst, o.imm); break;
      case Operand::kLocal: a_.mov(dst, local(o.slot)); break;
      case Operand::kReg:
        if (reg(o) != dst) a_.mov(dst, reg(o));
        break;
    }
  }
  // Store operand o (at stack position k) into m, with tmp as scratch.
  void store(const x86::Mem& m, const Operand& o, int k, const x86::Gp& tmp) {
    switch (o.kind) {
      case Operand::kMem:
        a_.mov(tmp, slot(k));
        a_.mov(m, tmp);
        break;
      case Operand::kImm:
        if (fits_i32(int64_t(o.imm))) {
          a_.mov(m, imm(int32_t(int64_t(o.imm))));
        } else {
          a_.mov(tmp, o.imm);
          a_.mov(m, tmp);
        }
        break;
      case Operand::kLocal:
        a_.mov(tmp, local(o.slot));
        a_.mov(m, tmp);
        break;
      case Operand::kReg: a_.mov(m, reg(o)); break;
    }
  }
  void free_reg(const Operand& o) {
    if (o.kind == Operand::kReg) used_[o.reg] = false;
  }
  void flush_entry(int k) {
    Operand& o = vs_[k];
    if (o.kind == Operand::kMem) return;
    store(slot(k), o, k, kTmp);
    free_reg(o);
    o.kind = Operand::kMem;
  }
  void flush(int below) {
    for (int k = 0; k < below; ++k) flush_entry(k);
  }
  void flush() { flush(int(vs_.size())); }
  // Write every operand that is not in its slot; the registers keep their
  // values (for out-of-line code that returns to the block).
  void flush_snapshot(const Snapshot& s) {
    for (int k = 0; k < int(s.size()); ++k)
      if (s[k].kind != Operand::kMem) store(slot(k), s[k], k, kTmp);
  }
  int alloc_reg() {
    for (int i = 0; i < kNumOperandRegs; ++i)
      if (!used_[i]) {
        used_[i] = true;
        return i;
      }
    for (int k = 0; k < int(vs_.size()); ++k)
      if (vs_[k].kind == Operand::kReg) {
        int r = vs_[k].reg;
        a_.mov(slot(k), kOperandRegs[r]);
        vs_[k].kind = Operand::kMem;
        return r;  // stays in use, now for the caller
      }
    return -1;  // cannot happen: an instruction needs at most one new register
  }
  Operand pop() {
    Operand o = vs_.back();
    vs_.pop_back();
    return o;
  }
  void drop(int n) {
    for (int i = 0; i < n; ++i) free_reg(pop());
  }
  void push_imm(uint64_t bits) {
    Operand o;
    o.kind = Operand::kImm;
    o.imm = bits;
    vs_.push_back(o);
  }
  void push_reg(int r) {
    Operand o;
    o.kind = Operand::kReg;
    o.reg = int8_t(r);
    vs_.push_back(o);
  }
  // Push the value now in kTmp.
  void push_tmp() {
    int r = alloc_reg();
    a_.mov(kOperandRegs[r], kTmp);
    push_reg(r);
  }
  // Before fp[s] changes: operands that still name it are read now.
  void protect_local(int s) {
    for (int k = 0; k < int(vs_.size()); ++k)
      if (vs_[k].kind == Operand::kLocal && vs_[k].slot == s) flush_entry(k);
  }
  int depth() const { return int(vs_.size()); }

  // --- out-of-line code ---
  void later(std::function<void()> f) { later_.push_back(std::move(f)); }
  // Continue in the interpreter at bytecode pc, with the operand stack as in
  // the snapshot (taken before the instruction).
  Label deopt(uint32_t pc, const Snapshot& s) {
    Label l = a_.newLabel();
    later([this, l, pc, s] {
      a_.bind(l);
      flush_snapshot(s);
      exit_interpret(pc, int(s.size()));
    });
    return l;
  }
  void exit_interpret(uint32_t pc, int depth) {
    a_.mov(CTX(fp), kFp);
    a_.mov(x86::dword_ptr(kCtx, int32_t(offsetof(NativeContext, pc))), imm(pc));
    a_.lea(kTmp, slot(depth));
    a_.mov(CTX(sp), kTmp);
    a_.mov(x86::eax, imm(uint32_t(NativeExit::Interpret)));
    a_.jmp(imm(stubs_.exit));
  }
  // A Throw exit: the error of the operation whose value would go to
  // stack position `at`; pc_after is past the instruction.
  void exit_throw(uint32_t pc_after, int at, bool tail) {
    a_.mov(CTX(fp), kFp);
    a_.mov(x86::dword_ptr(kCtx, int32_t(offsetof(NativeContext, pc))), imm(pc_after));
    a_.lea(kTmp, slot(at));
    a_.mov(CTX(sp), kTmp);
    a_.mov(x86::byte_ptr(kCtx, int32_t(offsetof(NativeContext, tail))), imm(tail ? 1 : 0));
    if (tail) {
      a_.mov(kTmp, local(int(ci_->nparams)));
      a_.mov(CTX(ret_fp), kTmp);
      a_.mov(kTmp, local(int(ci_->nparams) + 1));
      a_.mov(CTX(ret_pc), kTmp);
    }
    a_.mov(x86::eax, imm(uint32_t(NativeExit::Throw)));
    a_.jmp(imm(stubs_.exit));
  }
  Label throw_label(uint32_t pc_after, int at, bool tail) {
    Label l = a_.newLabel();
    later([this, l, pc_after, at, tail] {
      a_.bind(l);
      exit_throw(pc_after, at, tail);
    });
    return l;
  }
  // Registers a helper may clobber that can hold operands (and rdx): saved
  // around calls made from out-of-line code that returns into the block.
  // Eight pushes keep the stack aligned.
  void save_operand_regs() {
    for (int i = 0; i < kNumOperandRegs; ++i) a_.push(kOperandRegs[i]);
    a_.push(kTmp2);
  }
  void restore_operand_regs() {
    a_.pop(kTmp2);
    for (int i = kNumOperandRegs; i-- > 0;) a_.pop(kOperandRegs[i]);
  }
  void call_helper(const void* fn) {
    a_.mov(kTmp, uint64_t(reinterpret_cast<uintptr_t>(fn)));
    a_.call(kTmp);
  }
  // Out of line: call helper(ctx, pc, &slot(args_at)) with the operands of
  // the snapshot written to their slots, then rejoin with its value in kTmp;
  // kHelperNeedsVm continues in the interpreter at pc, kHelperThrew throws
  // with the value position result_at.
  Label slow_call(uint32_t pc, const Snapshot& s, const void* helper, int args_at, int result_at, uint32_t pc_after,
                  Label join, std::function<void()> on_value = nullptr) {
    Label l = a_.newLabel();
    later([=, this] {
      a_.bind(l);
      flush_snapshot(s);
      save_operand_regs();
      a_.mov(CTX(fp), kFp);
      a_.mov(x86::rdi, kCtx);
      a_.mov(x86::esi, imm(pc));
      a_.lea(x86::rdx, args_at >= 0 ? slot(args_at) : local(-args_at - 1));
      call_helper(helper);
      restore_operand_regs();
      Label not_vm = a_.newLabel(), not_threw = a_.newLabel();
      a_.cmp(kTmp, imm(int32_t(kHelperNeedsVm)));
      a_.jne(not_vm);
      exit_interpret(pc, int(s.size()));
      a_.bind(not_vm);
      a_.test(kTmp, kTmp);
      a_.jnz(not_threw);
      exit_throw(pc_after, result_at, false);
      a_.bind(not_threw);
      if (on_value) on_value();
      else a_.jmp(join);
    });
    return l;
  }

  // --- pieces of instructions ---
  // The global cell still holds the builtin the inline instruction stands
  // for (checked once per block and cell: nothing in a block can change it
  // but a set!, after which the checks start over).
  // Uses kTmp (rax, which the absolute load needs).
  void guard(Op op, Value cell, Label fail) {
    if (guarded_.count(cell.bits())) return;
    a_.mov(kTmp, x86::qword_ptr(uint64_t(reinterpret_cast<uintptr_t>(&cell_value(cell)))));
    a_.cmp(kTmp, x86::qword_ptr(literal(I.compiler().inline_originals()[op].bits())));
    a_.jne(fail);
    guarded_.insert(cell.bits());
  }
  // A 64-bit constant in the code's literal pool (after its code).
  Label literal(uint64_t v) {
    auto it = literals_.find(v);
    if (it != literals_.end()) return it->second;
    Label l = a_.newLabel();
    literals_.emplace(v, l);
    return l;
  }
  // The guards known to hold at the start of each block (see run): the
  // intersection over the edges into it.
  void note_edge(uint32_t target) {
    auto it = guarded_in_.find(target);
    if (it == guarded_in_.end()) {
      guarded_in_.emplace(target, guarded_);
      return;
    }
    for (auto g = it->second.begin(); g != it->second.end();) {
      if (guarded_.count(*g)) ++g;
      else g = it->second.erase(g);
    }
  }
  // Jump to fail unless r holds a heap object of type t.
  void check_type(const x86::Gp& r, Type t, Label fail) {
    a_.test(r.r8(), imm(7));
    a_.jnz(fail);
    a_.cmp(x86::byte_ptr(r), imm(type_byte(t)));
    a_.jne(fail);
  }
  void check_fixnum(const x86::Gp& r, Label fail) {
    a_.test(r.r8(), imm(1));
    a_.jz(fail);
  }
  // The test has jumped to `no` when the answer is #f and falls through when
  // it is #t: branch (fused with a JUMPF) or make the boolean in kTmp.
  void bool_result(Label no, bool fuse, Label on_true, Label on_false) {
    if (fuse) {
      a_.jmp(on_true);
      a_.bind(no);
      a_.jmp(on_false);
      return;
    }
    Label done = a_.newLabel();
    a_.mov(x86::eax, imm(imm_bits(kTrue)));
    a_.jmp(done);
    a_.bind(no);
    a_.mov(x86::eax, imm(imm_bits(kFalse)));
    a_.bind(done);
  }
  // kTmp = #t if the condition code cc holds, else #f.
  void bool_from_cc(x86::CondCode cc) {
    a_.set(cc, x86::al);
    a_.movzx(x86::eax, x86::al);
    a_.shl(x86::eax, imm(4));
    a_.or_(x86::eax, imm(imm_bits(kFalse)));
  }
  // A fixnum result in kTmp must stay in the fixnum range (value.hpp).
  void check_fixnum_range(Label fail) {
    a_.mov(kTmp3, kTmp);
    a_.add(kTmp3, kTmp3);
    a_.jo(fail);
  }
  // Bump-allocate `bytes` into kTmp, the header set to type t (and nvals
  // for generic objects); jumps to slow when the current hole is full.
  // Uses kTmp2 and r15.
  void inline_alloc(size_t bytes, Type t, int64_t nvals, Label slow) {
    char** bump = I.heap.bump_slot();
    int32_t limit_off = int32_t(reinterpret_cast<char*>(I.heap.limit_slot()) - reinterpret_cast<char*>(bump));
    a_.mov(kTmp2, uint64_t(reinterpret_cast<uintptr_t>(bump)));
    a_.mov(kTmp, x86::qword_ptr(kTmp2));
    a_.add(kTmp, imm(int32_t(bytes)));
    a_.cmp(kTmp, x86::qword_ptr(kTmp2, limit_off));
    a_.ja(slow);
    a_.mov(x86::qword_ptr(kTmp2), kTmp);
    a_.sub(kTmp, imm(int32_t(bytes)));
    // the block's start bitmap (Heap::note_start): bit (p mod block) / 8
    a_.mov(kTmp3, kTmp);
    a_.and_(kTmp3, imm(-int32_t(Heap::kBlockBytes)));
    a_.mov(x86::edx, x86::eax);
    a_.and_(x86::edx, imm(int32_t(Heap::kBlockBytes - 1)));
    a_.shr(x86::edx, imm(3));
    a_.bts(x86::qword_ptr(kTmp3), kTmp2);
    a_.mov(x86::qword_ptr(kTmp), imm(int32_t(type_byte(t))));
    if (nvals >= 0) a_.mov(x86::qword_ptr(kTmp, 8), imm(int32_t(nvals)));
  }
  // After storing into the object in holder: the write barrier.
  void write_barrier(const x86::Gp& holder) {
    Label slow = a_.newLabel(), back = a_.newLabel();
    a_.test(x86::byte_ptr(holder, kLoggedByte), imm(1));
    a_.jz(slow);
    a_.bind(back);
    later([this, slow, back, holder] {
      a_.bind(slow);
      save_operand_regs();
      a_.mov(x86::rsi, holder);
      a_.mov(x86::rdi, uint64_t(reinterpret_cast<uintptr_t>(&I.heap)));
      call_helper(reinterpret_cast<const void*>(&NativeHelpers::remember));
      restore_operand_regs();
      a_.jmp(back);
    });
  }
  // Pending work for a safe point (Vm::attention_pending): jumps to l.
  void attention_check(Label l) {
    a_.mov(kTmp2, uint64_t(reinterpret_cast<uintptr_t>(I.gil.waiting_counter())));
    a_.mov(x86::eax, x86::dword_ptr(kTmp2));
    a_.mov(kTmp2, uint64_t(reinterpret_cast<uintptr_t>(&I.break_requested)));
    a_.or_(x86::eax, x86::dword_ptr(kTmp2));
    a_.mov(kTmp2, uint64_t(reinterpret_cast<uintptr_t>(&I.attention)));
    a_.or_(x86::eax, x86::dword_ptr(kTmp2));
    a_.jnz(l);
  }
  // rsi = fixnum(slot offset of kFp from the stack base).
  void ret_fp_to(const x86::Gp& dst) {
    a_.mov(dst, kFp);
    a_.sub(dst, kStackBase);
    a_.shr(dst, imm(2));
    a_.or_(dst, imm(1));
  }
  // dst = the return pc of a call whose native landing is `landing` and
  // whose bytecode continues at pc_after (patched once the code is placed).
  void ret_pc_to(const x86::Gp& dst, Label landing, uint32_t pc_after) {
    patches_.push_back({a_.offset(), landing, pc_after});
    a_.long_().mov(dst, uint64_t(0x7fffffffffff0001ull));
  }
  // Return kTmp to the caller: native when it is, else exit.
  void emit_return() {
    uint32_t np = ci_->nparams;
    a_.mov(kTmp2, local(int(np) + 1));
    a_.mov(x86::rcx, local(int(np)));
    a_.test(kTmp2, kTmp2);
    a_.js(return_exit_);
    a_.mov(x86::rsi, kTmp2);
    a_.shr(x86::rsi, imm(kReturnPcBits + 1));
    a_.jz(return_exit_);
    a_.lea(kFp, x86::ptr(kStackBase, x86::rcx, 2, -4));
    a_.add(x86::rsi, kArenaBase);
    a_.jmp(x86::rsi);
  }
  // The callee of a call (operand at position `at`) is a procedure the
  // compiler can jump to directly: its checked-free entry, or null.
  const void* known_target(const Operand& callee, int argc, bool* self) {
    *self = false;
    auto simple_with = [&](const CodeInfo* c) { return c->simple && int(c->nreq) == argc; };
    if (callee.is_self) {
      if (!simple_with(ci_)) return nullptr;
      *self = true;
      return nullptr;
    }
    if (!is_closure(callee.known)) return nullptr;
    Value kcode = closure_code(callee.known);
    const CodeInfo* kci = code_info(kcode);
    if (!simple_with(kci)) return nullptr;
    if (kcode == code_) {
      *self = true;
      return nullptr;
    }
    if (kci->native_state != kNativeCompiled || !kci->native_entry) return nullptr;
    return known_entry_of(kci);
  }
  static const void* known_entry_of(const CodeInfo* c) {
    // the known entry follows the argument-count check of native_entry
    return c->native_known;
  }

  void emit_call(uint32_t pc, int argc, bool tail);
  void emit_self_tcall(uint32_t pc, int argc);
  void emit_inline(uint32_t pc, Op op, bool fuse, uint32_t jump_target, uint32_t fall_through, bool jump_if_true);
  bool emit_insn(uint32_t pc, uint32_t* next);
  void emit_prologue();

  Interp& I;
  CodeArena& arena_;
  const X64Stubs& stubs_;
  AppendOnlyRoots& pinned_;
  Value code_;
  CodeInfo* ci_;
  const uint32_t* insns_ = nullptr;
  int fs_ = 0;
  BytecodeShape shape_;
  CodeHolder holder_;
  x86::Assembler a_;
  std::vector<Label> block_;
  Label entry_, entry_known_, body_, return_exit_, bad_argc_, slow_entry_;
  Snapshot vs_;
  bool used_[kNumOperandRegs] = {};
  std::unordered_set<uint64_t> guarded_;
  std::unordered_map<uint32_t, std::unordered_set<uint64_t>> guarded_in_;
  std::vector<bool> back_target_;  // a backward jump reaches this pc
  std::unordered_map<uint64_t, Label> literals_;
  std::vector<uint32_t> loop_heads_;
  Value for_seq_;  // the builtin %for-seq, whose lists emit_call checks itself  // LOOP targets: native entries for the interpreter
  struct Patch {
    size_t at;
    Label landing;
    uint32_t pc_after;
  };
  std::vector<Patch> patches_;
  std::vector<std::function<void()>> later_;
  bool alloc_inline_ = true;
};

void X64Compiler::emit_prologue() {
  uint32_t np = ci_->nparams;
  if (ci_->simple) {
    // native callers: kArgc arguments at kFp, return slots in kRetFp/kRetPc
    a_.bind(entry_);
    a_.cmp(kArgc, imm(int32_t(ci_->nreq)));
    a_.jne(bad_argc_);
    a_.bind(entry_known_);
    a_.lea(kTmp, x86::ptr(kFp, int32_t((ci_->frame_slots + ci_->max_stack + 1) * 8)));
    a_.mov(kTmp2, CTX(stack_limit));
    a_.cmp(kTmp, x86::qword_ptr(kTmp2));
    a_.ja(slow_entry_);
    attention_check(slow_entry_);
    a_.mov(local(int(np)), kRetFp);
    a_.mov(local(int(np) + 1), kRetPc);
    for (uint32_t i = np + 2; i < ci_->frame_slots; ++i) a_.mov(local(int(i)), imm(imm_bits(kUndefined)));
    later([this] {
      // not for native code: the interpreter makes the call (arity errors,
      // stack overflow, safe points)
      a_.bind(slow_entry_);
      a_.mov(kArgc, imm(int32_t(ci_->nreq)));
      a_.bind(bad_argc_);
      a_.lea(kTmp, x86::ptr(kFp, -8));
      a_.mov(CTX(call_slot), kTmp);
      a_.mov(x86::dword_ptr(kCtx, int32_t(offsetof(NativeContext, argc))), kArgc);
      a_.mov(CTX(ret_fp), kRetFp);
      a_.mov(CTX(ret_pc), kRetPc);
      a_.mov(x86::eax, imm(uint32_t(NativeExit::Call)));
      a_.jmp(imm(stubs_.exit));
    });
  }
  a_.bind(body_);
}

// CALL and TCALL of the procedure at stack position depth-argc-1.
void X64Compiler::emit_call(uint32_t pc, int argc, bool tail) {
  int d = depth();
  int at = d - argc - 1;
  Operand callee = vs_[at];
  flush();
  uint32_t np = ci_->nparams;
  Label landing = a_.newLabel();
  Label generic = a_.newLabel(), not_closure = a_.newLabel(), vm_call = a_.newLabel();
  // Move the callee and the arguments down over the running frame (TCALL).
  auto move_down = [&] {
    for (int i = 0; i <= argc; ++i) {
      a_.mov(kTmp2, slot(at + i));
      a_.mov(local(i - 1), kTmp2);
    }
  };
  // Jump to a native entry with the return slots of the call.
  auto set_return = [&] {
    if (tail) {
      a_.mov(kRetFp, local(int(np)));
      a_.mov(kRetPc, local(int(np) + 1));
    } else {
      ret_fp_to(kRetFp);
      ret_pc_to(kRetPc, landing, pc + 1);
    }
  };
  if (!tail && argc == 2 && callee.kind == Operand::kImm && Value::from_bits(callee.imm) == for_seq_) {
    // (%for-seq s 'id), a for clause's sequence (front/for_macros.cpp): a
    // short proper list is its own normal form
    Label walk = a_.newLabel(), not_list = a_.newLabel();
    a_.mov(kTmp, slot(at + 1));
    a_.cmp(kTmp, imm(imm_bits(kNull)));
    a_.je(landing);
    a_.mov(kTmp2, kTmp);
    a_.mov(x86::ecx, imm(32));
    a_.bind(walk);
    a_.test(x86::dl, imm(7));
    a_.jnz(not_list);
    a_.cmp(x86::byte_ptr(kTmp2), imm(type_byte(Type::Pair)));
    a_.jne(not_list);
    a_.mov(kTmp2, x86::qword_ptr(kTmp2, kCdrOffset));
    a_.cmp(kTmp2, imm(imm_bits(kNull)));
    a_.je(landing);
    a_.dec(x86::ecx);
    a_.jnz(walk);
    a_.bind(not_list);
  }
  bool self = false;
  const void* direct = known_target(callee, argc, &self);
  if (self || direct) {
    if (!callee.is_self) {
      pinned_.push_back(callee.known);
      a_.mov(kTmp, slot(at));
      a_.mov(kTmp2, callee.known.bits());
      a_.cmp(kTmp, kTmp2);
      a_.jne(generic);
    }
    set_return();
    if (tail) move_down();
    else a_.lea(kFp, slot(at + 1));
    if (self) a_.jmp(entry_known_);
    else a_.jmp(imm(direct));
  }
  a_.bind(generic);
  a_.mov(kTmp, slot(at));
  check_type(kTmp, Type::Closure, not_closure);
  a_.mov(x86::rcx, x86::qword_ptr(kTmp, kValsOffset));
  a_.mov(x86::rcx, x86::qword_ptr(x86::rcx, kNativeEntryOffset));
  a_.test(x86::rcx, x86::rcx);
  a_.jz(vm_call);
  set_return();
  if (tail) move_down();
  else a_.lea(kFp, slot(at + 1));
  a_.mov(kArgc, imm(argc));
  a_.jmp(x86::rcx);

  // A primitive: called in place (in a tail call too: it cannot deepen the
  // Scheme stack), its value returned or pushed.
  a_.bind(not_closure);
  a_.test(kTmp.r8(), imm(7));
  a_.jnz(vm_call);
  a_.cmp(x86::byte_ptr(kTmp), imm(type_byte(Type::Primitive)));
  a_.jne(vm_call);
  a_.mov(CTX(fp), kFp);
  a_.mov(x86::rdi, kCtx);
  a_.lea(x86::rsi, slot(at));
  a_.mov(x86::edx, imm(argc));
  a_.mov(x86::ecx, imm(pc + 1));
  call_helper(reinterpret_cast<const void*>(&NativeHelpers::call_primitive));
  a_.cmp(kTmp, imm(int32_t(kHelperNeedsVm)));
  a_.je(vm_call);
  a_.test(kTmp, kTmp);
  a_.jz(throw_label(pc + 1, at, tail));
  if (tail) emit_return();
  else a_.jmp(landing);

  // Anything else: the interpreter makes the call, returning here.
  a_.bind(vm_call);
  set_return();  // (before the frame is overwritten)
  if (tail) {
    move_down();
    a_.lea(kTmp, local(-1));
  } else {
    a_.lea(kTmp, slot(at));
  }
  a_.mov(CTX(call_slot), kTmp);
  a_.mov(x86::dword_ptr(kCtx, int32_t(offsetof(NativeContext, argc))), imm(argc));
  a_.mov(CTX(ret_fp), kRetFp);
  a_.mov(CTX(ret_pc), kRetPc);
  a_.mov(x86::eax, imm(uint32_t(NativeExit::Call)));
  a_.jmp(imm(stubs_.exit));

  vs_.resize(size_t(at));
  if (!tail) {
    // the value arrives in kValue, kFp back at this frame
    a_.bind(landing);
    a_.mov(slot(at), kValue);
    Operand r;
    vs_.push_back(r);
  }
}

void X64Compiler::emit_self_tcall(uint32_t pc, int argc) {
  int d = depth();
  Snapshot snap = vs_;
  attention_check(deopt(pc, snap));
  // Operands that read parameters about to be overwritten are read first.
  for (int k = d - argc; k < d; ++k) {
    Operand& o = vs_[k];
    if (o.kind == Operand::kLocal && o.slot < argc) {
      int r = alloc_reg();
      a_.mov(kOperandRegs[r], local(o.slot));
      o.kind = Operand::kReg;
      o.reg = int8_t(r);
    }
  }
  for (int i = 0; i < argc; ++i) {
    int k = d - argc + i;
    const Operand& o = vs_[k];
    if (o.kind == Operand::kLocal && o.slot == i) continue;  // unchanged
    store(local(i), o, k, kTmp);
  }
  drop(argc);
  a_.jmp(body_);
}

// The inline primitive at pc; with fuse, it is followed by a JUMPF (a JUMPT
// when jump_if_true) that the comparison branches for directly.
void X64Compiler::emit_inline(uint32_t pc, Op op, bool fuse, uint32_t jump_target, uint32_t fall_through,
                              bool jump_if_true) {
  uint32_t w = insns_[pc];
  Value cell = ci_->consts[insn_ua(w)];
  int n = 0;
  for (const InlinePrim& p : kInlinePrims)
    if (p.op == op) n = p.nargs;
  int d = depth();
  int args_at = d - n;
  if (fuse) flush(args_at);
  Snapshot snap = vs_;
  Label join = a_.newLabel();
  // Fused: branch to the jump's target when the value is #f (JUMPF) or
  // true (JUMPT); the other case falls through to the next block.
  Label on_false = fuse ? block_[jump_if_true ? fall_through : jump_target] : Label();
  Label on_true = fuse ? block_[jump_if_true ? jump_target : fall_through] : Label();
  auto finish_bool = [&](x86::CondCode true_cc) {
    if (fuse && jump_if_true) {
      a_.j(true_cc, on_true);
    } else if (fuse) {
      a_.j(x86::negateCond(true_cc), on_false);
    } else {
      bool_from_cc(true_cc);
    }
  };
  auto on_value = [&]() -> std::function<void()> {
    if (!fuse) return nullptr;
    return [this, on_false, on_true] {
      a_.cmp(kTmp, imm(imm_bits(kFalse)));
      a_.je(on_false);
      a_.jmp(on_true);
    };
  }();
  Label slow_path = slow_call(pc, snap, reinterpret_cast<const void*>(&NativeHelpers::inline_slow), args_at, args_at,
                              pc, join, on_value);
  guard(op, cell, slow_path);
  const Operand* A = n >= 1 ? &vs_[args_at] : nullptr;
  const Operand* B = n >= 2 ? &vs_[args_at + 1] : nullptr;
  auto load_a = [&] { load(kTmp, *A, args_at); };
  auto load_b = [&] { load(kTmp2, *B, args_at + 1); };
  // b as a fixnum immediate usable in tagged arithmetic
  auto b_fix_imm = [&](int64_t scale, int64_t* out) {
    if (B->kind != Operand::kImm) return false;
    Value v = Value::from_bits(B->imm);
    if (!v.is_fixnum()) return false;
    int64_t t = v.as_fixnum() * scale;
    if (!fits_i32(t)) return false;
    *out = t;
    return true;
  };
  switch (op) {
    case OP_P_CAR:
    case OP_P_CDR:
      load_a();
      check_type(kTmp, Type::Pair, slow_path);
      a_.mov(kTmp, x86::qword_ptr(kTmp, op == OP_P_CAR ? kCarOffset : kCdrOffset));
      break;
    case OP_P_CADR: case OP_P_CDDR: case OP_P_CAAR: case OP_P_CDAR: {
      bool inner_car = op == OP_P_CAAR || op == OP_P_CDAR;
      bool outer_car = op == OP_P_CADR || op == OP_P_CAAR;
      load_a();
      check_type(kTmp, Type::Pair, slow_path);
      a_.mov(kTmp, x86::qword_ptr(kTmp, inner_car ? kCarOffset : kCdrOffset));
      check_type(kTmp, Type::Pair, slow_path);
      a_.mov(kTmp, x86::qword_ptr(kTmp, outer_car ? kCarOffset : kCdrOffset));
      break;
    }
    case OP_P_NULLP: case OP_P_NOT: {
      Value c = op == OP_P_NULLP ? kNull : kFalse;
      if (A->kind == Operand::kReg) a_.cmp(reg(*A), imm(imm_bits(c)));
      else if (A->kind == Operand::kLocal) a_.cmp(local(A->slot), imm(imm_bits(c)));
      else {
        load_a();
        a_.cmp(kTmp, imm(imm_bits(c)));
      }
      finish_bool(x86::CondCode::kE);
      break;
    }
    case OP_P_PAIRP: case OP_P_SYMBOLP: {
      Type t = op == OP_P_PAIRP ? Type::Pair : Type::Symbol;
      Label no = a_.newLabel();
      load_a();
      a_.test(x86::al, imm(7));
      a_.jnz(no);
      a_.cmp(x86::byte_ptr(kTmp), imm(type_byte(t)));
      a_.jne(no);
      bool_result(no, fuse, on_true, on_false);
      break;
    }
    case OP_P_EQ:
      load_a();
      load_b();
      a_.cmp(kTmp, kTmp2);
      finish_bool(x86::CondCode::kE);
      break;
    case OP_P_EQV: case OP_P_EQUAL: {
      // identical values are eqv? and equal?; for eqv?, values that are not
      // both numbers on the heap are not
      load_a();
      load_b();
      Label yes = a_.newLabel(), no = a_.newLabel();
      a_.cmp(kTmp, kTmp2);
      a_.je(yes);
      if (op == OP_P_EQV) {
        a_.test(x86::al, imm(7));
        a_.jnz(no);
        a_.test(x86::dl, imm(7));
        a_.jnz(no);
        a_.movzx(kTmp3.r32(), x86::byte_ptr(kTmp));
        // numbers on the heap compare by value
        for (Type t : {Type::Flonum, Type::Bignum, Type::Ratnum, Type::Complex}) {
          a_.cmp(kTmp3.r32(), imm(type_byte(t)));
          a_.je(slow_path);
        }
        a_.jmp(no);
      } else {
        a_.jmp(slow_path);
      }
      a_.bind(yes);
      bool_result(no, fuse, on_true, on_false);
      break;
    }
    case OP_P_ADD: case OP_P_SUB: {
      int64_t c;
      load_a();
      check_fixnum(kTmp, slow_path);
      if (b_fix_imm(2, &c)) {
        if (op == OP_P_ADD) a_.add(kTmp, imm(int32_t(c)));
        else a_.sub(kTmp, imm(int32_t(c)));
      } else {
        load_b();
        check_fixnum(kTmp2, slow_path);
        if (op == OP_P_ADD) {
          a_.sub(kTmp2, imm(1));
          a_.add(kTmp, kTmp2);
        } else {
          a_.sub(kTmp, kTmp2);
          a_.or_(kTmp, imm(1));
        }
      }
      check_fixnum_range(slow_path);
      break;
    }
    case OP_P_MUL:
      load_a();
      load_b();
      check_fixnum(kTmp, slow_path);
      check_fixnum(kTmp2, slow_path);
      a_.mov(kTmp4, kTmp);
      a_.sub(kTmp4, imm(1));
      a_.sar(kTmp2, imm(1));
      a_.imul(kTmp4, kTmp2);
      a_.jo(slow_path);
      a_.mov(kTmp, kTmp4);
      check_fixnum_range(slow_path);
      a_.or_(kTmp, imm(1));
      break;
    case OP_P_LT: case OP_P_GT: case OP_P_LE: case OP_P_GE: case OP_P_NUMEQ: {
      x86::CondCode cc = op == OP_P_LT   ? x86::CondCode::kL
                         : op == OP_P_GT ? x86::CondCode::kG
                         : op == OP_P_LE ? x86::CondCode::kLE
                         : op == OP_P_GE ? x86::CondCode::kGE
                                         : x86::CondCode::kE;
      int64_t c;
      load_a();
      check_fixnum(kTmp, slow_path);
      if (b_fix_imm(1, &c) && fits_i32(int64_t(B->imm))) {
        a_.cmp(kTmp, imm(int32_t(int64_t(B->imm))));
      } else {
        load_b();
        check_fixnum(kTmp2, slow_path);
        a_.cmp(kTmp, kTmp2);
      }
      finish_bool(cc);
      break;
    }
    case OP_P_ZEROP:
      load_a();
      check_fixnum(kTmp, slow_path);
      a_.cmp(kTmp, imm(1));
      finish_bool(x86::CondCode::kE);
      break;
    case OP_P_ADD1: case OP_P_SUB1:
      load_a();
      check_fixnum(kTmp, slow_path);
      if (op == OP_P_ADD1) a_.add(kTmp, imm(2));
      else a_.sub(kTmp, imm(2));
      check_fixnum_range(slow_path);
      break;
    case OP_P_VECTOR_REF:
    case OP_P_VECTOR_SET: {
      // kTmp: the vector, kTmp2: the index, checked against its length
      bool set = op == OP_P_VECTOR_SET;
      load_a();
      load_b();
      check_type(kTmp, Type::Vector, slow_path);
      if (set) {
        a_.test(x86::byte_ptr(kTmp, 1), imm(1 << kVectorImmutableBit));
        a_.jnz(slow_path);
      }
      check_fixnum(kTmp2, slow_path);
      a_.sar(kTmp2, imm(1));
      a_.js(slow_path);
      a_.mov(kTmp3.r32(), x86::dword_ptr(kTmp, 8));
      a_.cmp(kTmp2, kTmp3);
      a_.jae(slow_path);
      if (!set) {
        a_.mov(kTmp, x86::ptr(kTmp, kTmp2, 3, kValsOffset));
        break;
      }
      a_.lea(kTmp2, x86::ptr(kTmp, kTmp2, 3, kValsOffset));
      store(x86::qword_ptr(kTmp2), vs_[args_at + 2], args_at + 2, kTmp4);
      write_barrier(kTmp);
      a_.mov(x86::eax, imm(imm_bits(kVoid)));
      break;
    }
    case OP_P_MIN:
    case OP_P_MAX:
      // tagged fixnums compare as their values
      load_a();
      load_b();
      check_fixnum(kTmp, slow_path);
      check_fixnum(kTmp2, slow_path);
      a_.cmp(kTmp, kTmp2);
      if (op == OP_P_MIN) a_.cmovg(kTmp, kTmp2);
      else a_.cmovl(kTmp, kTmp2);
      break;
    case OP_P_BOX_UNBOX:
      load_a();
      check_type(kTmp, Type::Box, slow_path);
      a_.mov(kTmp, x86::qword_ptr(kTmp, kValsOffset));
      break;
    case OP_P_CONS:
      if (!alloc_inline_) {
        a_.jmp(slow_path);
        break;
      }
      inline_alloc(24, Type::Pair, -1, slow_path);
      store(x86::qword_ptr(kTmp, kCarOffset), *A, args_at, kTmp2);
      store(x86::qword_ptr(kTmp, kCdrOffset), *B, args_at + 1, kTmp2);
      break;
    default:
      a_.jmp(slow_path);
      break;
  }
  if (fuse) {
    // a comparison that did not branch continues at the next block
    drop(n);
    return;
  }
  a_.bind(join);
  drop(n);
  push_tmp();
}

bool X64Compiler::emit_insn(uint32_t pc, uint32_t* next) {
  uint32_t w = insns_[pc];
  Op op = insn_op(w);
  InsnEffect eff = insn_effect(insns_, ci_->ninsns, pc);
  *next = pc + uint32_t(eff.width);
  const Value* K = ci_->consts;
  switch (op) {
    case OP_NOP:
      return true;
    case OP_CONST: push_imm(K[insn_ua(w)].bits()); return true;
    case OP_FIXNUM: push_imm(Value::fixnum(insn_a(w)).bits()); return true;
    case OP_TRUE: push_imm(kTrue.bits()); return true;
    case OP_FALSE: push_imm(kFalse.bits()); return true;
    case OP_NIL: push_imm(kNull.bits()); return true;
    case OP_VOID: push_imm(kVoid.bits()); return true;
    case OP_LREF: {
      Operand o;
      o.kind = Operand::kLocal;
      o.slot = int32_t(insn_ua(w));
      vs_.push_back(o);
      return true;
    }
    case OP_LREF_CHECK: {
      Snapshot snap = vs_;
      a_.cmp(local(int(insn_ua(w))), imm(imm_bits(kUndefined)));
      a_.je(deopt(pc, snap));
      Operand o;
      o.kind = Operand::kLocal;
      o.slot = int32_t(insn_ua(w));
      vs_.push_back(o);
      return true;
    }
    case OP_LREF_UNBOX:
    case OP_LREF_UNBOX_CHECK:
    case OP_FREF:
    case OP_FREF_UNBOX:
    case OP_FREF_UNBOX_CHECK:
    case OP_SELF: {
      int r = alloc_reg();
      Snapshot snap = vs_;
      const x86::Gp& R = kOperandRegs[r];
      uint32_t i = insn_ua(w);
      if (op == OP_LREF_UNBOX || op == OP_LREF_UNBOX_CHECK) {
        a_.mov(R, local(int(i)));
      } else {
        a_.mov(R, local(-1));
        if (op != OP_SELF) a_.mov(R, x86::qword_ptr(R, kClosureFreeOffset + int32_t(i) * 8));
      }
      if (op == OP_LREF_UNBOX || op == OP_LREF_UNBOX_CHECK || op == OP_FREF_UNBOX || op == OP_FREF_UNBOX_CHECK)
        a_.mov(R, x86::qword_ptr(R, kValsOffset));
      if (op == OP_LREF_UNBOX_CHECK || op == OP_FREF_UNBOX_CHECK) {
        a_.cmp(R, imm(imm_bits(kUndefined)));
        a_.je(deopt(pc, snap));
      }
      push_reg(r);
      if (op == OP_SELF) vs_.back().is_self = true;
      return true;
    }
    case OP_GREF: {
      Value cell = K[insn_ua(w)];
      int r = alloc_reg();
      Snapshot snap = vs_;
      const x86::Gp& R = kOperandRegs[r];
      a_.mov(R, uint64_t(reinterpret_cast<uintptr_t>(&cell_value(cell))));
      a_.mov(R, x86::qword_ptr(R));
      a_.cmp(R, imm(imm_bits(kUndefined)));
      a_.je(deopt(pc, snap));
      push_reg(r);
      if (is_closure(cell_value(cell))) vs_.back().known = cell_value(cell);
      return true;
    }
    case OP_LSET:
    case OP_LSET_BOX: {
      int s = int(insn_ua(w));
      Operand o = pop();
      int k = depth();
      if (op == OP_LSET) {
        protect_local(s);
        if (!(o.kind == Operand::kLocal && o.slot == s)) store(local(s), o, k, kTmp);
      } else {
        a_.mov(kTmp2, local(s));
        store(x86::qword_ptr(kTmp2, kValsOffset), o, k, kTmp);
        write_barrier(kTmp2);
      }
      free_reg(o);
      return true;
    }
    case OP_FSET_BOX: {
      Operand o = pop();
      int k = depth();
      a_.mov(kTmp2, local(-1));
      a_.mov(kTmp2, x86::qword_ptr(kTmp2, kClosureFreeOffset + int32_t(insn_ua(w)) * 8));
      store(x86::qword_ptr(kTmp2, kValsOffset), o, k, kTmp);
      write_barrier(kTmp2);
      free_reg(o);
      return true;
    }
    case OP_LBOX: {
      int s = int(insn_ua(w));
      protect_local(s);
      Snapshot snap = vs_;
      Label join = a_.newLabel();
      Label slow = slow_call(pc, snap, reinterpret_cast<const void*>(&NativeHelpers::make_box), -s - 1, depth(), pc,
                             join);
      if (alloc_inline_) {
        inline_alloc(24, Type::Box, 1, slow);
        a_.mov(kTmp2, local(s));
        a_.mov(x86::qword_ptr(kTmp, kValsOffset), kTmp2);
      } else {
        a_.jmp(slow);
      }
      a_.bind(join);
      a_.mov(local(s), kTmp);
      return true;
    }
    case OP_GSET: {
      flush();
      a_.mov(CTX(fp), kFp);
      a_.mov(x86::rdi, kCtx);
      a_.mov(x86::esi, imm(pc));
      a_.lea(x86::rdx, slot(depth() - 1));
      call_helper(reinterpret_cast<const void*>(&NativeHelpers::set_global));
      a_.test(kTmp, kTmp);
      a_.jz(throw_label(pc + 1, depth() - 1, false));
      vs_.pop_back();
      guarded_.clear();  // the set! may have replaced a builtin
      return true;
    }
    case OP_POP:
      drop(1);
      return true;
    case OP_JUMP:
      flush();
      a_.jmp(block_[uint32_t(eff.jump)]);
      return true;
    case OP_LOOP: {
      // the interpreter takes the safe point and continues the loop
      Snapshot snap = vs_;
      attention_check(deopt(pc, snap));
      flush();
      loop_heads_.push_back(uint32_t(eff.jump));
      a_.jmp(block_[uint32_t(eff.jump)]);
      return true;
    }
    case OP_JUMPF:
    case OP_JUMPT: {
      Operand o = pop();
      int k = depth();
      flush();
      bool when_true = op == OP_JUMPT;
      if (o.kind == Operand::kImm) {
        if ((o.imm == kFalse.bits()) != when_true) a_.jmp(block_[uint32_t(eff.jump)]);
        return true;
      }
      if (o.kind == Operand::kReg) a_.cmp(reg(o), imm(imm_bits(kFalse)));
      else if (o.kind == Operand::kLocal) a_.cmp(local(o.slot), imm(imm_bits(kFalse)));
      else a_.cmp(slot(k), imm(imm_bits(kFalse)));
      free_reg(o);
      if (when_true) a_.jne(block_[uint32_t(eff.jump)]);
      else a_.je(block_[uint32_t(eff.jump)]);
      return true;
    }
    case OP_GUARD_CALLEE: {
      // the inlined body runs only while the procedure is the closure it was made from
      // (the body continues the block: its operands stay where they are,
      // and are written to their slots only on the way to the call)
      int k = depth() - int(insn_ua(w)) - 1;
      Snapshot snap = vs_;
      Label out = a_.newLabel(), call = block_[uint32_t(eff.jump)];
      later([this, out, call, snap] {
        a_.bind(out);
        flush_snapshot(snap);
        a_.jmp(call);
      });
      note_edge(uint32_t(eff.jump));
      load(kTmp, vs_[k], k);
      a_.mov(kTmp2, K[insns_[pc + 1]].bits());
      a_.cmp(kTmp, kTmp2);
      a_.jne(out);
      return true;
    }
    case OP_JUMPF_KEEP:
    case OP_JUMPT_KEEP:
      flush();
      a_.cmp(slot(depth() - 1), imm(imm_bits(kFalse)));
      if (op == OP_JUMPF_KEEP) a_.je(block_[uint32_t(eff.jump)]);
      else a_.jne(block_[uint32_t(eff.jump)]);
      vs_.pop_back();
      return true;
    case OP_JUMP_IF_SUPPLIED:
      flush();
      a_.cmp(local(int(insn_ua(w))), imm(imm_bits(kUnsupplied)));
      a_.jne(block_[uint32_t(eff.jump)]);
      return true;
    case OP_CLOSURE: {
      Value code = K[insn_ua(w)];
      uint32_t n = insns_[pc + 1];
      int at = depth() - int(n);
      Snapshot snap = vs_;
      Label join = a_.newLabel();
      Label slow = slow_call(pc, snap, reinterpret_cast<const void*>(&NativeHelpers::make_closure), at, at, pc + 1, join);
      size_t bytes = size_t(kValsOffset) + 8 * (1 + n);
      if (alloc_inline_ && bytes <= Heap::kLargeObjectBytes) {
        inline_alloc(bytes, Type::Closure, int64_t(1 + n), slow);
        a_.mov(kTmp2, code.bits());
        a_.mov(x86::qword_ptr(kTmp, kValsOffset), kTmp2);
        for (uint32_t i = 0; i < n; ++i)
          store(x86::qword_ptr(kTmp, kClosureFreeOffset + int32_t(i) * 8), vs_[at + int(i)], at + int(i), kTmp2);
      } else {
        a_.jmp(slow);
      }
      a_.bind(join);
      drop(int(n));
      push_tmp();
      return true;
    }
    case OP_CALL:
      emit_call(pc, int(insn_ua(w)), false);
      return true;
    case OP_TCALL:
      emit_call(pc, int(insn_ua(w)), true);
      return true;
    case OP_SELF_TCALL:
      emit_self_tcall(pc, int(insn_ua(w)));
      return true;
    case OP_RETURN: {
      Operand o = pop();
      load(kTmp, o, depth());
      free_reg(o);
      vs_.clear();
      for (bool& u : used_) u = false;
      emit_return();
      return true;
    }
    case OP_GDEF:
    case OP_P_HALT: {
      // not in procedure bodies worth compiling: the interpreter does them
      flush();
      exit_interpret(pc, depth());
      vs_.clear();
      return true;
    }
    default: {
      if (op >= OP_P_CAR && op < OP_P_HALT) {
        uint32_t after = *next;
        bool fuse = false;
        uint32_t target = 0;
        Op jop = after < ci_->ninsns ? insn_op(insns_[after]) : OP_NOP;
        if ((jop == OP_JUMPF || jop == OP_JUMPT) && !shape_.is(after, BytecodeShape::kLeader)) {
          bool is_bool_op = op == OP_P_NULLP || op == OP_P_NOT || op == OP_P_PAIRP || op == OP_P_SYMBOLP ||
                            op == OP_P_EQ || op == OP_P_EQV || op == OP_P_EQUAL || op == OP_P_LT || op == OP_P_GT ||
                            op == OP_P_LE || op == OP_P_GE || op == OP_P_NUMEQ || op == OP_P_ZEROP;
          if (is_bool_op) {
            fuse = true;
            target = uint32_t(int32_t(after) + 1 + insn_a(insns_[after]));
          }
        }
        if (fuse) {
          emit_inline(pc, op, true, target, after + 1, jop == OP_JUMPT);
          *next = after + 1;
        } else {
          emit_inline(pc, op, false, 0, 0, false);
        }
        return true;
      }
      return false;
    }
  }
}

bool X64Compiler::run(std::string* why) {
  insns_ = ci_->insns;
  fs_ = int(ci_->frame_slots);
  if (ci_->ninsns >= (1u << kReturnPcBits)) {
    *why = "too many instructions";
    return false;
  }
  shape_ = analyze_bytecode(insns_, ci_->ninsns);
  if (!shape_.ok()) {
    *why = shape_.error;
    return false;
  }
  if (shape_.has_halt) {
    *why = "a top-level thunk";
    return false;
  }
  if (uint32_t(shape_.max_depth) + 1 > ci_->max_stack) {
    *why = "the operand stack outgrows max_stack";
    return false;
  }
  alloc_inline_ = !I.heap.stress();
  uint64_t base = uint64_t(reinterpret_cast<uintptr_t>(arena_.cursor()));
  Environment env = Environment::host();
  holder_.init(env, base);
  // ERGO_JIT_DUMP=name: the assembly of the procedures whose name contains it, on stderr
  FileLogger logger(stderr);
  if (const char* d = std::getenv("ERGO_JIT_DUMP")) {
    Value name = code_name(code_);
    if (is_symbol(name) && symbol_name(name).find(d) != std::string_view::npos) {
      std::fprintf(stderr, "; native code of %s\n", std::string(symbol_name(name)).c_str());
      for (uint32_t pc = 0; pc < ci_->ninsns;) {
        InsnEffect e = insn_effect(insns_, ci_->ninsns, pc);
        std::fprintf(stderr, ";   %4u %s %d", pc, op_info(insn_op(insns_[pc])).name, insn_a(insns_[pc]));
        for (int x = 1; x < e.width; ++x) std::fprintf(stderr, " %u", insns_[pc + uint32_t(x)]);
        std::fprintf(stderr, "\n");
        pc += uint32_t(e.width ? e.width : 1);
      }
      holder_.setLogger(&logger);
    }
  }
  holder_.attach(&a_);
  block_.resize(ci_->ninsns);
  for (uint32_t pc = 0; pc < ci_->ninsns; ++pc)
    if (shape_.is(pc, BytecodeShape::kLeader)) block_[pc] = a_.newLabel();
  entry_ = a_.newLabel();
  entry_known_ = a_.newLabel();
  body_ = a_.newLabel();
  return_exit_ = a_.newLabel();
  bad_argc_ = a_.newLabel();
  slow_entry_ = a_.newLabel();
  emit_prologue();

  // Guards carry from a block into its successors; blocks are emitted in
  // order and every edge but a backward one comes from an earlier block, so
  // a block's edges are all known when it starts; the first block (the
  // target of SELF_TCALL), the targets of backward jumps and the landings
  // after calls (where anything may have changed) start with none.
  back_target_.assign(ci_->ninsns + 1, false);
  for (uint32_t pc = 0; pc < ci_->ninsns;) {
    InsnEffect e = insn_effect(insns_, ci_->ninsns, pc);
    if (e.jump >= 0 && uint32_t(e.jump) <= pc) back_target_[uint32_t(e.jump)] = true;
    pc += uint32_t(e.width ? e.width : 1);
  }
  bool falls_in = true;  // the previous instruction continues into this one
  for (uint32_t pc = 0; pc < ci_->ninsns;) {
    InsnEffect eff = insn_effect(insns_, ci_->ninsns, pc);
    if (!shape_.is(pc, BytecodeShape::kInsn)) {  // unreachable
      pc += uint32_t(eff.width ? eff.width : 1);
      continue;
    }
    if (shape_.is(pc, BytecodeShape::kLeader)) {
      if (falls_in) flush();
      for (bool& u : used_) u = false;
      a_.bind(block_[pc]);
      vs_.assign(size_t(shape_.depth[pc]), Operand());
      auto in = guarded_in_.find(pc);
      if (pc == 0 || back_target_[pc] || shape_.is(pc, BytecodeShape::kAfterCall) || in == guarded_in_.end())
        guarded_.clear();
      else
        guarded_ = in->second;
    }
    uint32_t next;
    if (!emit_insn(pc, &next)) {
      *why = std::string("unsupported instruction ") + op_info(insn_op(insns_[pc])).name;
      return false;
    }
    uint32_t last = next > pc + uint32_t(eff.width) ? next - 1 : pc;
    Op op = insn_op(insns_[last]);
    falls_in = !(op == OP_JUMP || op == OP_LOOP || op == OP_RETURN || op == OP_TCALL || op == OP_SELF_TCALL ||
                 op == OP_GDEF || op == OP_P_HALT);
    InsnEffect last_eff = insn_effect(insns_, ci_->ninsns, last);
    if (last_eff.jump >= 0) note_edge(uint32_t(last_eff.jump));
    if (falls_in && !last_eff.is_call && shape_.is(next, BytecodeShape::kLeader)) note_edge(next);
    pc = next;
  }
  // the exit of a return to an interpreted frame or to C++
  a_.bind(return_exit_);
  a_.mov(CTX(value), kTmp);
  a_.mov(CTX(ret_fp), x86::rcx);
  a_.mov(CTX(ret_pc), kTmp2);
  a_.lea(kTmp, x86::ptr(kFp, -8));
  a_.mov(CTX(sp), kTmp);
  a_.mov(x86::eax, imm(uint32_t(NativeExit::Return)));
  a_.jmp(imm(stubs_.exit));
  for (size_t i = 0; i < later_.size(); ++i) later_[i]();  // (stubs may add more)
  if (!literals_.empty()) {
    a_.align(AlignMode::kData, 8);
    for (auto& [v, l] : literals_) {
      a_.bind(l);
      a_.embedUInt64(v);
    }
  }

  if (holder_.flatten() || holder_.resolveUnresolvedLinks() || holder_.relocateToBase(base)) {
    *why = "the assembler failed";
    return false;
  }
  size_t size = holder_.codeSize();
  size_t code_bytes = (size + 7) & ~size_t(7);
  size_t table_bytes = loop_heads_.empty() ? 0 : 8 * (1 + 2 * loop_heads_.size());
  if (code_bytes + table_bytes + 16 > arena_.remaining()) {
    *why = "the code arena is full";
    return false;
  }
  uint8_t* dst = arena_.cursor();
  holder_.copyFlattenedData(dst, size, CopySectionFlags::kPadSectionBuffer);
  uint64_t chunk = arena_.offset_of(dst);
  for (const Patch& p : patches_) {
    uint64_t landing = chunk + holder_.labelOffsetFromBase(p.landing);
    uint64_t v = make_return_pc(p.pc_after, landing).bits();
    std::memcpy(dst + p.at + 2, &v, 8);  // the imm64 of REX.W B8+r
  }
  if (table_bytes) {
    auto* table = reinterpret_cast<uint64_t*>(dst + code_bytes);
    table[0] = loop_heads_.size();
    for (size_t i = 0; i < loop_heads_.size(); ++i) {
      table[1 + 2 * i] = loop_heads_[i];
      table[2 + 2 * i] = uint64_t(reinterpret_cast<uintptr_t>(dst + holder_.labelOffsetFromBase(block_[loop_heads_[i]])));
    }
    ci_->native_loops = table;
  }
  arena_.commit(table_bytes ? code_bytes + table_bytes : size);
  if (ci_->simple) {
    ci_->native_entry = dst + holder_.labelOffsetFromBase(entry_);
    ci_->native_known = dst + holder_.labelOffsetFromBase(entry_known_);
  }
  ci_->native_body = dst + holder_.labelOffsetFromBase(body_);
  ci_->native_state = kNativeCompiled;
  return true;
}

}  // namespace

bool compile_x64(Interp& I, CodeArena& arena, const X64Stubs& stubs, AppendOnlyRoots& pinned, Value code,
                 std::string* why) {
  X64Compiler c(I, arena, stubs, pinned, code);
  return c.run(why);
}

bool emit_x64_trampoline(CodeArena& arena, NativeEnterFn* enter, X64Stubs* stubs) {
  uint64_t base = uint64_t(reinterpret_cast<uintptr_t>(arena.cursor()));
  CodeHolder holder;
  holder.init(Environment::host(), base);
  x86::Assembler a(&holder);
  Label exit = a.newLabel();
  // enter(ctx = rdi, fp = rsi, target = rdx, value = rcx)
  a.push(x86::rbx);
  a.push(x86::rbp);
  a.push(x86::r12);
  a.push(x86::r13);
  a.push(x86::r14);
  a.push(kTmp3);
  a.sub(x86::rsp, imm(8));
  a.mov(kCtx, x86::rdi);
  a.mov(kFp, x86::rsi);
  a.mov(kStackBase, x86::ptr(kCtx, int32_t(offsetof(NativeContext, stack_base))));
  a.mov(kArenaBase, x86::ptr(kCtx, int32_t(offsetof(NativeContext, arena_base))));
  a.mov(kValue, x86::rcx);
  a.jmp(x86::rdx);
  // exit: eax = the NativeExit
  a.bind(exit);
  a.add(x86::rsp, imm(8));
  a.pop(kTmp3);
  a.pop(x86::r14);
  a.pop(x86::r13);
  a.pop(x86::r12);
  a.pop(x86::rbp);
  a.pop(x86::rbx);
  a.ret();
  if (holder.flatten() || holder.resolveUnresolvedLinks() || holder.relocateToBase(base)) return false;
  size_t size = holder.codeSize();
  if (size > arena.remaining()) return false;
  uint8_t* dst = arena.cursor();
  holder.copyFlattenedData(dst, size, CopySectionFlags::kPadSectionBuffer);
  arena.commit(size);
  *enter = reinterpret_cast<NativeEnterFn>(dst);
  stubs->exit = dst + holder.labelOffsetFromBase(exit);
  return true;
}

}  // namespace ergo
