// line_printer.hpp — writing a value on one line: the engine of display/write/print and of pretty-print's attempts.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "print/print_graph.hpp"
#include "print/printer.hpp"

namespace ergo {

// Text being printed, with the column a line-counting Racket port would
// report: a newline or a return starts column 0, any other character (code
// point) advances by one, and a tab moves to the next multiple of 8 counted
// from where the port started, on the port's first line (Racket's printing
// ports are relocated to the column they start at), from 0 on later lines.
//
// A limit, when set, turns the output into a one-line attempt, which Racket
// makes on a port of its own starting at the current column: once that
// port's column after a put exceeds the limit, exceeded() is true and
// printers stop.
class PrintOut {
 public:
  PrintOut(std::string& text, size_t start_column)
      : text_(text), column_(start_column), origin_(start_column) {}

  void put(std::string_view s);
  void put(char c) { put(std::string_view(&c, 1)); }
  void spaces(size_t n) { put(std::string(n, ' ')); }
  void newline() { put('\n'); }
  size_t column() const { return column_; }
  std::string& text() { return text_; }

  void set_limit(size_t limit) {
    limited_ = true;
    limit_ = limit;
    attempt_column_ = attempt_origin_ = column_;
    exceeded_ = false;
  }
  void clear_limit() { limited_ = false; exceeded_ = false; }
  bool exceeded() const { return exceeded_; }

  struct Mark {
    size_t size;
    size_t column;
    size_t origin;
  };
  Mark mark() const { return {text_.size(), column_, origin_}; }
  void reset(Mark m) { text_.resize(m.size); column_ = m.column; origin_ = m.origin; }

 private:
  static void advance(size_t& column, size_t& origin, unsigned char c) {
    if (c == '\n' || c == '\r') {
      column = 0;
      origin = 0;
    } else if (c == '\t') {
      column = origin + ((column - origin) / 8 + 1) * 8;
    } else if ((c & 0xC0) != 0x80) {
      ++column;
    }
  }
  std::string& text_;
  size_t column_;
  size_t origin_;  // where tab stops are counted from on the current line
  bool limited_ = false;
  size_t limit_ = 0;
  size_t attempt_column_ = 0;
  size_t attempt_origin_ = 0;
  bool exceeded_ = false;
};

// Racket's quote depth in print style: Off for write and display; Unquoted
// where a datum still needs its quote or constructor; Quoted inside '...
enum class Quoting : int8_t { Off = -1, Unquoted = 0, Quoted = 1 };

// The built-in printer (display, write, print, format) and the one-line
// writer inside pretty-print differ in small ways: the built-in write and
// display never abbreviate (quote x) as 'x, the built-in print abbreviates
// before deciding between quote and constructor notation, and pretty-print
// abbreviates only `unquote` in a list tail, (a . ,b).
enum class PrintFlavor { Builtin, Pretty };

// The parts of a compound value, in the order the printer shows them between
// its parentheses. A sequence may open with a name written bare (marker): the
// constructor of constructor notation, (list ...), (vector ...), (pt ...),
// or the struct:name of #(struct:pt ...).
struct PrintSeq {
  enum Kind : uint8_t {
    List,         // src: the rest of a list; a non-null final cdr is a dotted tail
    Star,         // constructor list*/cons: src's elements, then its final tail as an element
    Vector,       // src: a vector
    Fields,       // src: a struct; its fields
    BoxContent,   // src: a box; its content
    HashFlat,     // src: a hash table; key value key value ... (constructor notation)
    HashEntries,  // src: a hash table; one (key . value) item per entry
    Entry,        // one hash entry: src the key, aux the value (a dotted tail, never a list)
    SetElements,  // src: a racket/set set's hash table; its keys
  };
  enum ItemKind : uint8_t { End, Element, EntryItem, Tail };
  struct Item {
    ItemKind kind;
    Value value;
    Value aux;  // EntryItem: the entry's value (value is its key)
  };

  Kind kind = List;
  Value src;
  Value aux;
  uint32_t index = 0;        // next element (vectors, fields, hash entries); Star, Entry: progress
  const char* marker = nullptr;  // constructor name
  Value marker_name;         // struct name symbol (written with write), or empty
  bool marker_struct_prefix = false;  // "struct:" before marker_name
  bool angle = false;        // opens with "#<" and closes with ">" (#<set: 1 2>), not parentheses
  const std::vector<std::pair<Value, Value>>* order = nullptr;  // hash entries in printing order (reachable through src)

  bool has_marker() const { return marker || !marker_name.is_empty_slot(); }
};

// A stack of printer frames (each holding a PrintSeq named seq). The
// frames' Values live in a RootedValues beside them (frame i's at
// 3i .. 3i+2), so the collector sees them; the copies kept in the frames
// themselves are cleared.
template <class Frame>
class SeqFrameStack {
 public:
  explicit SeqFrameStack(Heap& heap) : values_(heap) {}
  size_t size() const { return frames_.size(); }
  bool empty() const { return frames_.empty(); }
  void push(const Frame& f) {
    frames_.push_back(without_values(f));
    values_.push_back(f.seq.src);
    values_.push_back(f.seq.aux);
    values_.push_back(f.seq.marker_name);
  }
  Frame top() const {
    Frame f = frames_.back();
    size_t base = values_.size() - 3;
    f.seq.src = values_[base];
    f.seq.aux = values_[base + 1];
    f.seq.marker_name = values_[base + 2];
    return f;
  }
  void replace_top(const Frame& f) {
    frames_.back() = without_values(f);
    size_t base = values_.size() - 3;
    values_[base] = f.seq.src;
    values_[base + 1] = f.seq.aux;
    values_[base + 2] = f.seq.marker_name;
  }
  void pop() {
    frames_.pop_back();
    for (int i = 0; i < 3; ++i) values_.pop_back();
  }

 private:
  static Frame without_values(Frame f) {
    f.seq.src = Value();
    f.seq.aux = Value();
    f.seq.marker_name = Value();
    return f;
  }
  std::vector<Frame> frames_;
  RootedValues values_;
};

// Writes values on one line into a PrintOut. The traversal is iterative:
// its work stack lives in C++ heap memory (the Values in a RootedValues), so
// deep nesting costs no C++ stack.
class LinePrinter {
 public:
  LinePrinter(Interp& I, PrintGraph& graph, PrintStyle style, PrintFlavor flavor);

  // Write v. Returns false when out's limit was exceeded (the text written
  // so far is then incomplete).
  bool write(PrintOut& out, Value v, Quoting q);
  // Write one hash-table entry as "(key . value)".
  bool write_entry(PrintOut& out, Value key, Value value, Quoting q);

  // --- pieces shared with the pretty-printer ---
  Interp& interp() { return I; }
  PrintGraph& graph() { return graph_; }
  PrintStyle style() const { return style_; }
  // In print style, write the quote a datum needs and return the quoting
  // inside it; values that need constructor notation stay Unquoted.
  Quoting to_quoted(PrintOut& out, Quoting q, Value v);
  // Write a sequence's marker.
  void write_marker(PrintOut& out, const PrintSeq& seq);
  // The next item of seq (advancing it).
  PrintSeq::Item next_item(PrintSeq& seq);
  // Would next_item return End / an element (not a dotted tail)?
  bool seq_at_end(const PrintSeq& seq);
  bool seq_has_element(const PrintSeq& seq);
  // Write the text that opens compound v before its parenthesis (the quote
  // of print style, "#", "#s", "#hasheq", "#&") and return the sequence of
  // its parts with the quoting inside it; constructor notation shows up as
  // the sequence's marker ("list", "vector", the struct's name). A pair must
  // come with the quoting to_quoted already gave it; with convert_pairs an
  // unquoted pair becomes (list ...), (list* ...) or (cons ...). A box in
  // datum form (#&x) has no parenthesis: is_box_prefix is then set and the
  // content, box_value(v), is printed in its place.
  struct Opened {
    PrintSeq seq;
    Quoting quoting;
    bool is_box_prefix;
  };
  Opened open_compound(PrintOut& out, Value v, Quoting q, bool convert_pairs);
  // The hash table's entries (indices into its entry vector) in printing
  // order: sorted when every key is a boolean, character, real number,
  // symbol, keyword, string, null, void or eof; insertion order otherwise.
  const std::vector<std::pair<Value, Value>>& hash_order(Value h);
  // The elements of a racket/set set's table in printing order (the table's own).
  const std::vector<std::pair<Value, Value>>& set_order(Value table);
  // The label prefix of a compound: writes "#n#" and returns true when v was
  // printed before, or writes "#n=" when v is labelled and seen first.
  bool write_label(PrintOut& out, Value v);
  // The read-macro prefix of (quote x)-like lists, or nullptr.
  const char* read_macro_prefix(Value list);
  // The prefix when a list tail starting with sym prints abbreviated, as
  // in (a . ,b), or nullptr.
  const char* tail_macro_prefix(Value sym, Quoting q);
  // Write an atom (anything print_is_compound rejects, symbols included).
  void write_atom(PrintOut& out, Value v, Quoting q);

 private:
  struct Frame {
    PrintSeq seq;
    Quoting quoting;
    bool first;        // no element written yet
    bool check_tail;   // List: labels and unquote on the tails
    bool skip_label;   // List in constructor notation: the first tail is the list itself
  };
  void push(const Frame& f);
  Frame load_top();
  void store_top(const Frame& f);
  void pop();
  // Begin printing v: atoms are written at once, compounds push a frame.
  void start(PrintOut& out, Value v, Quoting q);
  void step(PrintOut& out);
  // Step until the frames above `base` are done (or the limit is exceeded).
  bool run(PrintOut& out, size_t base);

  Interp& I;
  PrintGraph& graph_;
  PrintStyle style_;
  PrintFlavor flavor_;
  SeqFrameStack<Frame> frames_;
  std::unordered_map<const Object*, std::vector<std::pair<Value, Value>>> hash_orders_;
  std::unordered_map<const Object*, std::vector<std::pair<Value, Value>>> set_orders_;
};

}  // namespace ergo
