// char_classes.hpp — Unicode character classes used when writing characters, strings and symbols.
#pragma once

namespace ergo {

// Racket's char-graphic?: a letter, mark, number, punctuation or symbol.
bool char_is_graphic(char32_t c);
// Racket's char-blank?: a tab or a space separator (general category Zs).
bool char_is_blank(char32_t c);
// Racket's char-whitespace?: the Unicode White_Space property.
bool char_is_whitespace(char32_t c);

}  // namespace ergo
