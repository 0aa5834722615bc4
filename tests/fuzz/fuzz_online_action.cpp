// fuzz_online_action.cpp — libFuzzer target: what a TCP peer sends to an online interface is read and checked as ERGO reads it.
//
// The input is the text of a peer: it is read from a port with the peers'
// read depth (Interp::limits.peer_read_depth), datum after datum, as an
// 'in interface's reader does, and each datum is judged as the online run
// judges it (%action? from lib/ergo/online.scm): #f is skipped, a non-action
// stops the run (its description is made for the message), an action is
// applied with change-state to a small basic action theory inside
// save-state-excursion, so that no input changes the state the next one sees.
// A read error or an ERGO error is the peer's fault; anything else aborts.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "data/port.hpp"
#include "fuzz_support.hpp"
#include "vm/vm.hpp"

using namespace ergo;

static const char* const kTheory = R"scheme(
(define-fluents floor 1 doors '() load 0.0)
(define-action (up n) #:prereq (< floor 10) floor (+ floor n))
(define-action (down n) floor (- floor n))
(define-action (open d) doors (cons d doors))
(define-action close-all doors '())
(define-action (carry w) load (+ load w))
(define (%fuzz-take-actions in)
  (with-handlers ((exn:fail? exn-message))
    (save-state-excursion
      (let loop ((taken 0))
        (let ((a (read in)))
          (cond ((eof-object? a) taken)
                ((not a) (loop taken))
                ((not (%action? a)) (%describe-value a))
                (else (when (legal-action? a) (change-state a))
                      (loop (+ taken 1)))))))))
)scheme";

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Engine& engine = ergo_fuzz::engine();
  Interp& I = engine.interp();
  static const Value take = [&] {
    if (!engine.eval(kTheory, false)) {
      std::fprintf(stderr, "fuzz_online_action: the theory does not load: %s\n", engine.last_error().c_str());
      std::abort();
    }
    return I.global_value("%fuzz-take-actions");
  }();
  auto* port = new StringInputPort(std::string(reinterpret_cast<const char*>(data), size), "peer");
  port->set_read_depth_limit(I.limits.peer_read_depth);
  Value in = make_port_object(I, port);
  try {
    I.call1(take, in);  // read errors are exn:fail too, caught in Scheme
  } catch (SchemeError& e) {
    std::fprintf(stderr, "fuzz_online_action: raised past the handler: %s\n", describe_uncaught(I, e.payload).c_str());
    std::abort();
  }
  return 0;
}
