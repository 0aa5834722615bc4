// socket_port.hpp — ports on a connected TCP socket: one input and one output port per connection.
#pragma once

#include <memory>

#include "data/port.hpp"

namespace ergo {

// The two ports of a connection share the socket. Each holds its own
// duplicate of the descriptor, so either may be closed first: closing the
// output port sends end of file to the peer (shutdown for writing), closing
// the input port stops reading; the socket goes away with the last one.
//
// Reads return what has arrived (eof once the peer has closed its side);
// writes go out when the buffer mode says so ('block: on flush-output,
// close, or a full buffer; 'none: at once). Errors of the connection (a
// reset, writing to a peer that has gone) raise exn:fail:network with
// Racket's wording; they never raise SIGPIPE.
class SocketPort : public FdPort {
 public:
  SocketPort(Interp& I, std::string name, int fd, unsigned direction);
  void close() override;
  bool is_terminal() const override { return false; }

 protected:
  void flush_output() override;
  size_t get(char* buf, size_t n) override;

 private:
  Interp& I;
};

// Make the input and output port objects of a connected socket (takes
// ownership of fd).
std::pair<Value, Value> make_socket_ports(Interp& I, int fd, const std::string& name);

}  // namespace ergo
