// controller.cpp — a C++ controller that loads an ERGO program, asks ergo-do for a plan and performs it.
#include <ergo/engine.hpp>

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  const char* program = argc > 1 ? argv[1] : "lamps.scm";
  ergo::Engine ergo;  // one interpreter with ERGO loaded
  if (!ergo.load_file(program)) {
    std::cerr << ergo.last_error() << "\n";
    return 1;
  }
  // Run the ERGO program offline and keep its list of actions in `plan`.
  if (!ergo.eval("(define plan (ergo-do (light-all)))", false)) {
    std::cerr << ergo.last_error() << "\n";
    return 1;
  }
  std::string length;
  ergo.eval_to_string("(if plan (length plan) 0)", &length);
  std::cout << "ERGO found " << length << " actions\n";
  for (int i = 0; i < std::stoi(length); ++i) {
    std::string action;
    ergo.eval_to_string("(list-ref plan " + std::to_string(i) + ")", &action);
    std::cout << "robot: performing " << action << "\n";  // a real robot would move here
  }
  return 0;
}
