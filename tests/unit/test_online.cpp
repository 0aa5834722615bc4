// test_online.cpp — unit tests of threads, channels and TCP through the embedding API (loopback only).
#include <catch2/catch.hpp>

#include <string>

#include "ergo/engine.hpp"

using ergo::Engine;

namespace {

std::string value_of(Engine& e, const std::string& text) {
  std::string out;
  if (!e.eval_to_string(text, &out)) return "error: " + e.last_error();
  return out;
}

}  // namespace

TEST_CASE("threads hand values over channels in order", "[online]") {
  Engine e;
  CHECK(value_of(e, R"((let ([ch (make-channel)])
                         (thread (lambda () (for ([i 5]) (channel-put ch (* i i)))))
                         (for/list ([i 5]) (channel-get ch))))") == "(0 1 4 9 16)");
  CHECK(value_of(e, "(let ([t (thread (lambda () (sleep 0.01)))]) (thread-wait t) 'done)") == "done");
  CHECK(value_of(e, "(sync/timeout 0.01 (make-channel))") == "#f");
}

TEST_CASE("a TCP round trip on loopback", "[online]") {
  Engine e;
  const char* program = R"((let* ([listener (tcp-listen 0 4 #t "127.0.0.1")]
                                  [port (let-values ([(a p b q) (tcp-addresses listener #t)]) p)]
                                  [server (thread (lambda ()
                                            (let-values ([(in out) (tcp-accept listener)])
                                              (write (list 'echo (read in)) out)
                                              (flush-output out)
                                              (close-output-port out))))])
                             (let-values ([(in out) (tcp-connect "127.0.0.1" port)])
                               (write '(move! 3) out)
                               (newline out)
                               (flush-output out)
                               (let* ([answer (read in)] [after (read in)])
                                 (thread-wait server)
                                 (tcp-close listener)
                                 (list answer (eof-object? after))))))";
  CHECK(value_of(e, program) == "((echo (move! 3)) #t)");
}

TEST_CASE("TCP failures are Scheme errors with Racket's wording", "[online]") {
  Engine e;
  // a port nobody listens on: take one, then close it
  std::string refused = value_of(e, R"((let* ([l (tcp-listen 0 4 #t "127.0.0.1")]
                                              [p (let-values ([(a p b q) (tcp-addresses l #t)]) p)])
                                         (tcp-close l)
                                         (with-handlers ([exn:fail:network? exn-message])
                                           (tcp-connect "127.0.0.1" p))))");
  CHECK(refused.find("tcp-connect: connection failed") != std::string::npos);
  std::string taken = value_of(e, R"((let* ([l (tcp-listen 0 4 #f "127.0.0.1")]
                                            [p (let-values ([(a p b q) (tcp-addresses l #t)]) p)])
                                       (begin0 (with-handlers ([exn:fail:network? exn-message])
                                                 (tcp-listen p 4 #f "127.0.0.1"))
                                               (tcp-close l))))");
  CHECK(taken.find("tcp-listen: listen failed") != std::string::npos);
  CHECK(value_of(e, "(tcp-listen 70000)").find("contract violation") != std::string::npos);
}
