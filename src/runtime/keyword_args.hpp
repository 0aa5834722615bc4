// keyword_args.hpp — splitting a primitive's arguments into positional ones and #:keyword options.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>
#include <string_view>

#include "core/interp.hpp"
#include "print/printer.hpp"

namespace ergo {

// A primitive registered with kPrimKeywords receives `#:key value` pairs
// among its ordinary arguments. KeywordArgs moves the positional arguments
// to the front of args (in order) and remembers the value of each allowed
// keyword. An unknown keyword, or one without a value, raises the error
// Racket's application raises. Keyword values are Values on the VM stack
// (args), so they stay alive for the duration of the primitive.
class KeywordArgs {
 public:
  static constexpr int kMaxKeys = 16;

  KeywordArgs(Interp& I, const char* who, Value* args, int argc, std::initializer_list<std::string_view> allowed)
  {
    for (auto k : allowed) {
      if (nkeys_ == kMaxKeys) break;
      names_[nkeys_] = k;
      values_[nkeys_++] = kUnsupplied;
    }
    // Checked before anything moves, so that the message lists the
    // arguments as given.
    for (int i = 0; i < argc; ++i) {
      if (!is_keyword(args[i])) continue;
      int k = index_of(keyword_name(args[i]));
      if (k < 0 || i + 1 >= argc) fail(I, who, args, argc, args[i], k >= 0);
      ++i;
    }
    int w = 0;
    for (int i = 0; i < argc; ++i) {
      if (is_keyword(args[i])) {
        values_[index_of(keyword_name(args[i]))] = args[i + 1];
        ++i;
      } else {
        args[w++] = args[i];
      }
    }
    positional_ = w;
  }

  // Racket's "\n  arguments...:" part of an application error: the
  // positional arguments in order, then each keyword with its value, by
  // keyword name.
  static std::string arguments_listing(Interp& I, const Value* args, int argc) {
    std::string msg = "\n  arguments...:";
    std::vector<std::pair<std::string, std::string>> keyed;
    for (int i = 0; i < argc; ++i) {
      if (is_keyword(args[i]) && i + 1 < argc) {
        keyed.emplace_back(print_to_string(I, args[i], PrintStyle::Write),
                           print_to_string(I, args[i + 1], PrintStyle::Print));
        ++i;
      } else {
        msg += "\n   " + print_to_string(I, args[i], PrintStyle::Print);
      }
    }
    std::stable_sort(keyed.begin(), keyed.end(), [](auto& x, auto& y) { return x.first < y.first; });
    for (auto& [k, v] : keyed) msg += "\n   " + k + " " + v;
    return msg;
  }

  // Number of positional arguments (now at args[0..positional()) ).
  int positional() const { return positional_; }
  // The value passed for a keyword (its name without "#:"), or kUnsupplied.
  Value get(std::string_view name) const {
    int k = index_of(name);
    return k < 0 ? kUnsupplied : values_[k];
  }
  bool has(std::string_view name) const { return !get(name).is_unsupplied(); }
  // A boolean option: any value but #f is true; dflt when not passed.
  bool flag(std::string_view name, bool dflt) const {
    Value v = get(name);
    return v.is_unsupplied() ? dflt : v.is_true();
  }

 private:
  int index_of(std::string_view name) const {
    for (int k = 0; k < nkeys_; ++k)
      if (names_[k] == name) return k;
    return -1;
  }

  [[noreturn]] static void fail(Interp& I, const char* who, const Value* args, int argc, Value kw, bool missing_value) {
    std::string msg = missing_value ? "application: missing argument for keyword\n  procedure: "
                                    : "application: procedure does not expect an argument with given keyword\n  procedure: ";
    msg += who;
    msg += missing_value ? "\n  keyword: " : "\n  given keyword: ";
    msg += print_to_string(I, kw, PrintStyle::Write);
    msg += arguments_listing(I, args, argc);
    throw_exn(I, ExnKind::Contract, msg);
  }

  std::string_view names_[kMaxKeys];
  Value values_[kMaxKeys];
  int nkeys_ = 0;
  int positional_ = 0;
};

}  // namespace ergo
