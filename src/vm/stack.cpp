// stack.cpp — the VM's stack: its reservation, overflow and reserve, roots, and frames for messages.
#include <sys/mman.h>

#include <cstdio>
#include <cstdlib>

#include "front/compiler.hpp"
#include "core/process_exit.hpp"
#include "vm/vm.hpp"

namespace ergo {

Vm::Vm(Interp& interp, size_t stack_bytes) : I(interp) {
  stack_bytes_ = stack_bytes;
  void* p = mmap(nullptr, stack_bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) {
    std::fprintf(stderr, "ergo: cannot reserve the Scheme stack\n");
    std::abort();
  }
  stack_base_ = static_cast<Value*>(p);
  // Keep a margin so that primitives spreading arguments have room, and an
  // overflow reserve (see check_stack) above the ordinary limit.
  size_t slots = stack_bytes_ / sizeof(Value);
  size_t reserve = slots / 16;
  stack_hard_limit_ = stack_base_ + slots - 4096;
  stack_normal_limit_ = stack_hard_limit_ - reserve;
  stack_limit_ = stack_normal_limit_;
  sp_ = stack_base_;
  level_base_ = stack_base_;
  raise_proc = kFalse;
  native_.vm = this;
  native_.interp = &I;
  native_.stack_base = stack_base_;
  native_.stack_limit = &stack_limit_;
  native_.inline_originals = I.compiler().inline_originals();
  native_.error = &native_error_;
  I.heap.add_root_scanner(this);
}

Vm::~Vm() {
  I.heap.remove_root_scanner(this);
  munmap(stack_base_, stack_bytes_);
}

void Vm::scan_roots(Heap& heap) {
  heap.mark_range(stack_base_, sp_);
  heap.mark_value(handlers);
  heap.mark_value(winders);
  heap.mark_value(raise_proc);
}

// A stack overflow raises a Scheme exception, and the handlers of that
// exception run on top of the full stack: so the first overflow opens the
// reserve for them. The reserve is re-armed once the stack is back well
// below the ordinary limit (checked in apply, which the REPL and the loader
// go through for every form, and when a continuation is invoked, which is how
// a handler escapes). Overflowing the reserve too means the handlers
// themselves recurse without end: that is reported and the process exits.
void Vm::check_stack(Value* top) {
  if (top > stack_limit_) {
    if (stack_limit_ == stack_hard_limit_) {
      std::fprintf(stderr, "ergo: out of memory: the Scheme stack is exhausted while handling a stack overflow\n");
      std::fflush(stderr);
      exit_process(70);
    }
    stack_limit_ = stack_hard_limit_;
    throw_exn(I, ExnKind::OutOfMemory,
              "out of memory: Scheme recursion too deep (the stack limit of " +
                  std::to_string(stack_bytes_ >> 20) + " MB is reached)");
  }
}

// ---------------------------------------------------------------------------
// Frames, for error messages
// ---------------------------------------------------------------------------

namespace {
SrcLoc lookup_srcloc(const CodeInfo* ci, const uint32_t* pc) {
  if (!ci->nsrcmap || !pc) return ci->loc;
  uint64_t off = uint64_t(pc - ci->insns);
  SrcLoc best = ci->loc;
  for (uint32_t i = 0; i < ci->nsrcmap; ++i) {
    if (ci->srcmap[2 * i] < off) best = SrcLoc::unpack(ci->srcmap[2 * i + 1]);
    else break;
  }
  return best;
}
}  // namespace

SrcLoc Vm::current_location() const {
  if (tail_site_code_) return lookup_srcloc(tail_site_code_, tail_site_pc_);
  if (!fp_ || fp_ <= stack_base_ || fp_ > sp_) return {};
  Value f = fp_[-1];
  if (!is_closure(f)) return {};
  const CodeInfo* ci = code_info(closure_code(f));
  if (pc_ < ci->insns || pc_ > ci->insns + ci->ninsns) return ci->loc;
  return lookup_srcloc(ci, pc_);
}

std::vector<SrcLoc> Vm::backtrace(size_t max_frames) const {
  std::vector<SrcLoc> out;
  const Value* fp = fp_;
  const uint32_t* pc = pc_;
  if (tail_site_code_) {
    // the running frame was replaced by a tail call: resume at its return
    out.push_back(lookup_srcloc(tail_site_code_, tail_site_pc_));
    Value rfp = tail_site_ret_fp_, rpc = tail_site_ret_pc_;
    if (!rfp.is_fixnum() || !rpc.is_fixnum() || rpc.as_fixnum() < 0) return out;
    fp = stack_base_ + rfp.as_fixnum();
    if (!is_closure(fp[-1])) return out;
    pc = code_info(closure_code(fp[-1]))->insns + return_bytecode_offset(rpc);
  }
  while (fp && fp > stack_base_ && fp <= sp_ && out.size() < max_frames) {
    Value f = fp[-1];
    if (!is_closure(f)) break;
    const CodeInfo* ci = code_info(closure_code(f));
    SrcLoc l = (pc >= ci->insns && pc <= ci->insns + ci->ninsns) ? lookup_srcloc(ci, pc) : ci->loc;
    if (l.known()) out.push_back(l);
    Value rfp = fp[ci->nparams], rpc = fp[ci->nparams + 1];
    if (!rfp.is_fixnum() || !rpc.is_fixnum() || rpc.as_fixnum() < 0) break;
    fp = stack_base_ + rfp.as_fixnum();
    Value cf = fp[-1];
    if (!is_closure(cf)) break;
    pc = code_info(closure_code(cf))->insns + return_bytecode_offset(rpc);
  }
  return out;
}

}  // namespace ergo
