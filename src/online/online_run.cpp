// online_run.cpp — the online hooks of the ERGO machine, delegated to Scheme procedures.
#include "online/online_run.hpp"

#include "ergo/machine.hpp"
#include "ergo/program.hpp"
#include "data/procs.hpp"

namespace ergo {

namespace {

// The procedures stay reachable through the arguments of the primitive call
// (on the VM stack) for the whole run.
class SchemeHooks : public OnlineHooks {
 public:
  SchemeHooks(Interp& I, Value apply, Value send, Value wait) : I(I), apply_(apply), send_(send), wait_(wait) {}
  void apply_exogenous() override { I.call0(apply_); }
  void send_endogenous(Value action) override { I.call1(send_, action); }
  void wait_for_exogenous(Value seconds) override { I.call1(wait_, seconds); }

 private:
  Interp& I;
  Value apply_, send_, wait_;
};

Value p_ergo_run_online(Interp& I, Value* a, int) {
  if (!is_program(a[0])) throw_exn(I, ExnKind::Fail, "Argument to ergo-do is not an ERGO program");
  for (int i = 1; i <= 3; ++i)
    if (!is_procedure_value(I, a[i])) throw_wrong_type(I, "%ergo-run-online", "procedure?", a[i]);
  SchemeHooks hooks(I, a[1], a[2], a[3]);
  return run_program(I, a[0], DoMode::Online, &hooks);
}

}  // namespace

void register_online_run(Interp& I) { I.define_primitive("%ergo-run-online", p_ergo_run_online, 4, 4); }

}  // namespace ergo
