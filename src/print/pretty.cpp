// pretty.cpp — the pretty-printer: Racket's pretty-print layout, driven by an explicit stack.
#include "print/pretty.hpp"

#include "data/port.hpp"
#include "runtime/print_prims.hpp"

#include <string_view>
#include <vector>

#include "print/line_printer.hpp"

namespace ergo {

namespace {

// How a list that does not fit is laid out (Racket's style table). The
// comments show the shape; `count` is how many elements after the head the
// list must have for the style to apply.
enum class Style : uint8_t {
  None,
  Lambda,      // (lambda (x)      first element on the head's line, laid out as a list,
               //   body)          the rest indented by 2
  If,          // (if test         first element on the head's line, the rest indented by 2
               //   then else)
  Cond,        // (cond            every element aligned, clauses laid out as lists
               //  clause ...)
  Case,        // (case key        key on the head's line, clauses indented by 2 as lists
               //   clause ...)
  And,         // (and a           the elements aligned after the head
               //      b)
  Let,         // (let name (bindings)   like Lambda, with an optional name
               //   body)
  Begin,       // (begin           everything indented by 2
               //   body)
  Do,          // (do (specs)      two list-shaped elements, then the body indented by 2
               //     (test)
               //   body)
  Module,      // (module name lang    two elements on the head's line, the rest aligned
               //   body)               two columns in
  SyntaxCase,  // like Module, with list-shaped elements
  MakeObject,  // (make-object class   one element on the head's line
               //   arg)
};

struct StyleEntry {
  std::string_view name;
  Style style;
};

const StyleEntry kStyleTable[] = {
    {"lambda", Style::Lambda},
    {"λ", Style::Lambda},
    {"define", Style::Lambda},
    {"define-macro", Style::Lambda},
    {"define-syntax", Style::Lambda},
    {"syntax-rules", Style::Lambda},
    {"shared", Style::Lambda},
    {"unless", Style::Lambda},
    {"when", Style::Lambda},
    {"if", Style::If},
    {"set!", Style::If},
    {"set!-values", Style::If},
    {"cond", Style::Cond},
    {"case-lambda", Style::Cond},
    {"case", Style::Case},
    {"class", Style::Case},
    {"and", Style::And},
    {"or", Style::And},
    {"import", Style::And},
    {"export", Style::And},
    {"require", Style::And},
    {"require-for-syntax", Style::And},
    {"require-for-template", Style::And},
    {"provide", Style::And},
    {"link", Style::And},
    {"public", Style::And},
    {"private", Style::And},
    {"override", Style::And},
    {"rename", Style::And},
    {"inherit", Style::And},
    {"field", Style::And},
    {"init", Style::And},
    {"let", Style::Let},
    {"letrec", Style::Let},
    {"let*", Style::Let},
    {"let-values", Style::Let},
    {"letrec-values", Style::Let},
    {"let*-values", Style::Let},
    {"let-syntax", Style::Let},
    {"letrec-syntax", Style::Let},
    {"let-syntaxes", Style::Let},
    {"letrec-syntaxes", Style::Let},
    {"begin", Style::Begin},
    {"begin0", Style::Begin},
    {"do", Style::Do},
    {"letrec-syntaxes+values", Style::Do},
    {"module", Style::Module},
    {"send", Style::Module},
    {"syntax-case", Style::SyntaxCase},
    {"instantiate", Style::SyntaxCase},
    {"make-object", Style::MakeObject},
};

Style style_of_symbol(Value sym) {
  std::string_view n = symbol_name(sym);
  for (const StyleEntry& e : kStyleTable)
    if (e.name == n) return e.style;
  return Style::None;
}

// How an element that does not fit is laid out: as an expression (its head
// may select a style), or as a plain list (bindings, formals, clauses).
enum class Layout : uint8_t { None, Expr, ExprList };

// Something to print: a value, or a hash-table entry (key . value).
struct Piece {
  Value value;
  Value entry_value;
  bool is_entry = false;
};

constexpr size_t kIndentBody = 2;

class PrettyPrinter {
 public:
  PrettyPrinter(Interp& I, PrintGraph& graph, PrintStyle style, size_t width)
      : graph_(graph), line_(I, graph, style, PrintFlavor::Pretty), width_(width), frames_(I.heap) {}

  void print(PrintOut& out, Value v, Quoting q) {
    if (width_ == kPrettyUnlimited) {
      line_.write(out, v, q);
      return;
    }
    pr(out, Piece{v, Value(), false}, 0, Layout::Expr, q);
    while (!frames_.empty()) step(out);
  }

 private:
  // A layout in progress (Racket's pp-down loop, or pp-general's phases).
  struct Frame {
    enum Kind : uint8_t { Down, General } kind;
    PrintSeq seq;       // the elements still to print
    Quoting quoting;
    size_t extra;       // closing parentheses that will follow this list
    size_t icol;        // Down: column of the next element; General: col1, the body column
    size_t col2;        // Down: column of the elements after the first; General: col3
    Layout item;        // Down: layout of the elements; General: of the body
    Layout part1, part2;  // General: layouts of the elements on the head's line
    uint8_t phase;      // General: which part comes next
    bool check_first, check_rest;  // Down: labels on the list's tails
    bool need_space;    // Down: the next element needs a separating space
    bool first;         // Down: nothing printed yet
    bool marker_pending;
    bool skip_label;    // Down: the first tail is the list itself (constructor notation)
    bool closing;       // Down: only the closing parenthesis is left
  };

  // --- the frame stack (Values in a RootedValues: heap invariant 1) ---------
  void push(const Frame& f) { frames_.push(f); }
  Frame load_top() { return frames_.top(); }
  void pop() { frames_.pop(); }
  void store_top(const Frame& f) { frames_.replace_top(f); }

  // --- output helpers ---------------------------------------------------------
  // Move to column `to`: on the same line when the current column is before
  // it (with need_space, strictly before), otherwise on a new line.
  static void indent(PrintOut& out, size_t to, bool need_space = true) {
    size_t col = out.column();
    if (need_space ? to <= col : to < col) {
      out.newline();
      out.spaces(to);
    } else {
      out.spaces(to - col);
    }
  }

  void write_flat(PrintOut& out, const Piece& p, Quoting q) {
    if (p.is_entry) line_.write_entry(out, p.value, p.entry_value, q);
    else line_.write(out, p.value, q);
  }

  // --- pr: print a piece, breaking it only when it does not fit --------------
  void pr(PrintOut& out, Piece p, size_t extra, Layout layout, Quoting q) {
    for (;;) {
      bool can_multi = p.is_entry || print_is_compound(p.value);
      int label = can_multi && !p.is_entry ? graph_.label_of(p.value) : -1;
      if (!can_multi || (label >= 0 && graph_.label_number(label) >= 0)) {
        write_flat(out, p, q);
        return;
      }
      // Try one line.
      PrintOut::Mark mark = out.mark();
      PrintGraph::Checkpoint cp = graph_.checkpoint();
      long limit = long(width_) - long(extra);
      out.set_limit(limit < 0 ? 0 : size_t(limit));
      bool fits = limit >= 0;
      if (fits) {
        write_flat(out, p, q);
        fits = !out.exceeded();
      }
      out.clear_limit();
      if (fits) return;
      out.reset(mark);
      graph_.rollback(cp);
      if (label >= 0) {
        int n = graph_.define_label(label, false);
        out.put("#" + std::to_string(n) + "=");
      }
      if (p.is_entry) {
        PrintSeq entry;
        entry.kind = PrintSeq::Entry;
        entry.src = p.value;
        entry.aux = p.entry_value;
        pp_pair(out, entry, extra, layout, q);
        return;
      }
      Value v = p.value;
      if (is_pair(v)) {
        Quoting inner = line_.to_quoted(out, q, v);
        LinePrinter::Opened o = line_.open_compound(out, v, inner, true);
        if (o.seq.has_marker()) pp_list(out, o.seq, extra, Layout::Expr, true, inner);
        else pp_pair(out, o.seq, extra, layout, inner);
        return;
      }
      LinePrinter::Opened o = line_.open_compound(out, v, q, true);
      if (o.is_box_prefix) {  // #&x: x takes the box's place
        p = Piece{box_value(v), Value(), false};
        q = o.quoting;
        continue;
      }
      pp_list(out, o.seq, extra, Layout::Expr, false, o.quoting);
      return;
    }
  }

  // A pair (or entry) that does not fit, laid out as `layout` says.
  void pp_pair(PrintOut& out, const PrintSeq& seq, size_t extra, Layout layout, Quoting q) {
    if (layout == Layout::ExprList) pp_list(out, seq, extra, Layout::Expr, true, q);
    else pp_expr(out, seq, extra, q);
  }

  // Does the list have `count` more elements after its head, with no
  // labelled tail among them?
  bool no_sharing(const PrintSeq& seq, int count) {
    if (seq.kind == PrintSeq::Entry) return count == 0;
    Value l = seq.src;
    for (int i = 0;; ++i) {
      if (!is_pair(l)) return false;
      if (graph_.has_labels() && graph_.label_of(cdr(l)) >= 0) return false;
      if (i == count) return true;
      l = cdr(l);
    }
  }

  void pp_expr(PrintOut& out, PrintSeq seq, size_t extra, Quoting q) {
    if (seq.kind == PrintSeq::List) {
      Value l = seq.src;
      const char* prefix = line_.read_macro_prefix(l);
      if (prefix && !(graph_.has_labels() && graph_.label_of(cdr(l)) >= 0)) {
        out.put(prefix);
        pr(out, Piece{car(cdr(l)), Value(), false}, extra, Layout::Expr, q);
        return;
      }
    }
    Value head = seq.kind == PrintSeq::List ? car(seq.src) : seq.src;
    Style style = is_symbol(head) ? style_of_symbol(head) : Style::None;
    switch (style) {
      case Style::Lambda:
        if (no_sharing(seq, 1)) return pp_general(out, seq, extra, false, Layout::ExprList, Layout::None, Layout::Expr, q);
        break;
      case Style::If:
        if (no_sharing(seq, 1)) return pp_general(out, seq, extra, false, Layout::Expr, Layout::None, Layout::Expr, q);
        break;
      case Style::Cond:
        if (no_sharing(seq, 0)) return pp_list(out, seq, extra, Layout::ExprList, true, q);
        break;
      case Style::Case:
        if (no_sharing(seq, 1)) return pp_general(out, seq, extra, false, Layout::Expr, Layout::None, Layout::ExprList, q);
        break;
      case Style::And:
        if (no_sharing(seq, 0)) return pp_call(out, seq, extra, Layout::Expr, q);
        break;
      case Style::Let: {
        bool named = seq.kind == PrintSeq::List && is_pair(cdr(seq.src)) && is_symbol(car(cdr(seq.src)));
        if (no_sharing(seq, named ? 2 : 1))
          return pp_general(out, seq, extra, named, Layout::ExprList, Layout::None, Layout::Expr, q);
        break;
      }
      case Style::Begin:
        if (no_sharing(seq, 0)) return pp_general(out, seq, extra, false, Layout::None, Layout::None, Layout::Expr, q);
        break;
      case Style::Do:
        if (no_sharing(seq, 2))
          return pp_general(out, seq, extra, false, Layout::ExprList, Layout::ExprList, Layout::Expr, q);
        break;
      case Style::Module:
        if (no_sharing(seq, 2)) return pp_two_up(out, seq, extra, Layout::Expr, q);
        break;
      case Style::SyntaxCase:
        if (no_sharing(seq, 2)) return pp_two_up(out, seq, extra, Layout::ExprList, q);
        break;
      case Style::MakeObject:
        if (no_sharing(seq, 1)) return pp_one_up(out, seq, extra, Layout::ExprList, q);
        break;
      case Style::None:
        break;
    }
    pp_list(out, seq, extra, Layout::Expr, true, q);
  }

  // Write the next element of seq on one line (a head).
  void write_next_flat(PrintOut& out, PrintSeq& seq, Quoting q) {
    PrintSeq::Item it = line_.next_item(seq);
    line_.write(out, it.value, q);
  }

  Frame down_frame(const PrintSeq& seq, size_t icol, size_t col2, size_t extra, Layout item, bool check_first,
                   bool check_rest, bool need_space, Quoting q) {
    Frame f{};
    f.kind = Frame::Down;
    f.seq = seq;
    f.quoting = q;
    f.extra = extra;
    f.icol = icol;
    f.col2 = col2;
    f.item = item;
    f.check_first = check_first;
    f.check_rest = check_rest;
    f.need_space = need_space;
    f.first = true;
    f.marker_pending = seq.has_marker();
    f.skip_label = seq.has_marker() && seq.kind == PrintSeq::List;
    f.closing = false;
    return f;
  }

  // (item1
  //  item2
  //  item3)
  //
  // #<set:
  //  item1
  //  item2>
  void pp_list(PrintOut& out, const PrintSeq& seq, size_t extra, Layout item, bool check, Quoting q) {
    out.put(seq.angle ? "#<" : "(");
    size_t col = out.column();
    push(down_frame(seq, col, seq.angle ? col - 1 : col, extra, item, false, check, false, q));
  }

  // (head item1
  //       item2)
  void pp_call(PrintOut& out, PrintSeq seq, size_t extra, Layout item, Quoting q) {
    out.put("(");
    write_next_flat(out, seq, q);
    size_t col = out.column() + 1;
    push(down_frame(seq, col, col, extra, item, true, true, true, q));
  }

  // (head item1 item2
  //   item3)
  void pp_two_up(PrintOut& out, PrintSeq seq, size_t extra, Layout item, Quoting q) {
    out.put("(");
    size_t col = out.column();
    write_next_flat(out, seq, q);
    out.put(" ");
    write_next_flat(out, seq, q);
    push(down_frame(seq, out.column() + 1, col + 1, extra, item, true, true, true, q));
  }

  // (head item1
  //   item2)
  void pp_one_up(PrintOut& out, PrintSeq seq, size_t extra, Layout item, Quoting q) {
    out.put("(");
    size_t col = out.column();
    write_next_flat(out, seq, q);
    push(down_frame(seq, out.column() + 1, col + 1, extra, item, true, true, true, q));
  }

  // (head [name] part1
  //              part2
  //   body ...)
  void pp_general(PrintOut& out, PrintSeq seq, size_t extra, bool named, Layout part1, Layout part2, Layout body,
                  Quoting q) {
    size_t col = out.column();
    out.put("(");
    write_next_flat(out, seq, q);
    if (named && line_.seq_has_element(seq)) {
      out.put(" ");
      write_next_flat(out, seq, q);
    }
    Frame f{};
    f.kind = Frame::General;
    f.seq = seq;
    f.quoting = q;
    f.extra = extra;
    f.icol = col + kIndentBody;
    f.col2 = out.column() + 1;
    f.item = body;
    f.part1 = part1;
    f.part2 = part2;
    f.phase = 1;
    push(f);
  }

  void step(PrintOut& out) {
    Frame f = load_top();
    if (f.kind == Frame::General) return step_general(out, f);
    step_down(out, f);
  }

  void step_general(PrintOut& out, Frame& f) {
    while (f.phase <= 2) {
      Layout part = f.phase == 1 ? f.part1 : f.part2;
      ++f.phase;
      if (part == Layout::None || !line_.seq_has_element(f.seq)) continue;
      PrintSeq::Item it = line_.next_item(f.seq);
      size_t extra = line_.seq_at_end(f.seq) ? f.extra + 1 : 0;
      indent(out, f.col2);
      store_top(f);
      pr(out, piece_of(it), extra, part, f.quoting);
      return;
    }
    // The body: one element per line at the body column.
    Frame down = down_frame(f.seq, f.icol, f.icol, f.extra, f.item, false, true, true, f.quoting);
    down.marker_pending = false;
    down.skip_label = false;
    store_top(down);
  }

  static Piece piece_of(const PrintSeq::Item& it) {
    if (it.kind == PrintSeq::EntryItem) return Piece{it.value, it.aux, true};
    return Piece{it.value, Value(), false};
  }

  void step_down(PrintOut& out, Frame& f) {
    if (f.closing) {
      out.put(")");
      pop();
      return;
    }
    PrintSeq& seq = f.seq;
    if (f.marker_pending) {
      indent(out, f.icol, f.need_space);
      line_.write_marker(out, seq);
      f.marker_pending = false;
      f.first = false;
      f.icol = f.col2;
      f.need_space = true;
      store_top(f);
      return;
    }
    bool check = f.first ? f.check_first : f.check_rest;
    if (seq.kind == PrintSeq::List && check && !f.skip_label && is_pair(seq.src) && graph_.has_labels()) {
      int label = graph_.label_of(seq.src);
      if (label >= 0) {
        indent(out, f.col2);
        out.put(".");
        indent(out, f.col2);
        int n = graph_.label_number(label);
        if (n >= 0) {
          out.put("#" + std::to_string(n) + "#)");
          pop();
          return;
        }
        Value tail = seq.src;
        f.closing = true;
        store_top(f);
        pr(out, Piece{tail, Value(), false}, f.extra, f.item, f.quoting);
        return;
      }
    }
    if (!f.first) f.skip_label = false;
    PrintSeq::Item it = line_.next_item(seq);
    switch (it.kind) {
      case PrintSeq::End:
        out.put(seq.angle ? ">" : ")");
        pop();
        return;
      case PrintSeq::Element:
      case PrintSeq::EntryItem: {
        size_t extra = line_.seq_at_end(seq) ? f.extra + 1 : 0;
        indent(out, f.icol, f.need_space);
        f.icol = f.col2;
        f.need_space = true;
        f.first = false;
        store_top(f);
        pr(out, piece_of(it), extra, f.item, f.quoting);
        return;
      }
      case PrintSeq::Tail:
        indent(out, f.col2);
        out.put(".");
        indent(out, f.col2);
        f.closing = true;
        store_top(f);
        pr(out, piece_of(it), f.extra + 1, f.item, f.quoting);
        return;
    }
  }

  PrintGraph& graph_;
  LinePrinter line_;
  size_t width_;
  SeqFrameStack<Frame> frames_;
};

}  // namespace

void pretty_print(Interp& I, std::string& out, Value v, PrintStyle style, size_t width, size_t start_col) {
  bool quoting = style == PrintStyle::Print;
  PrintGraph graph(I, v, quoting, false);
  PrintOut o(out, start_col);
  PrettyPrinter p(I, graph, style, width);
  p.print(o, v, quoting ? Quoting::Unquoted : Quoting::Off);
}

void print_results(Interp& I, Value v, bool from_current_column) {
  Port& out = I.output_port();
  auto one = [&](Value x) {
    if (x.is_void()) return;
    std::string s;
    pretty_print(I, s, x, PrintStyle::Print, pretty_print_width(I), from_current_column ? out.column() : 0);
    s += '\n';
    out.write(s);
  };
  if (is_type(v, Type::Values)) {
    auto g = as_generic(v);
    for (uint32_t i = 0; i < g->nvals; ++i) one(g->vals[i]);
  } else {
    one(v);
  }
}

}  // namespace ergo
