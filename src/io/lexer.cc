#include "d2k/io/lexer.h"

#include <cctype>

namespace d2k {
namespace {

bool is_ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)); }

}  // namespace

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::Identifier: return "identifier " + quoted(t.text);
    case TokenKind::Number: return "number " + quoted(t.text);
    case TokenKind::String: return "string \"" + t.text.substr(0, 40) + "\"";
    case TokenKind::Char: return "character '" + t.text + "'";
    case TokenKind::Symbol: return quoted(t.text);
    case TokenKind::Label: return "label `#" + t.text + "`";
    case TokenKind::End: return "end of file";
  }
  return "token";
}

Lexer::Lexer(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {}

SourceLocation Lexer::here() const { return {file_, line_, column_}; }

void Lexer::fail(const Token& at, const std::string& expected) const {
  throw InputError(at.where, "expected " + expected + ", found " + describe(at));
}

const Token& Lexer::peek() {
  if (!has_peek_) {
    peeked_ = scan();
    has_peek_ = true;
  }
  return peeked_;
}

Token Lexer::next() {
  peek();
  has_peek_ = false;
  return peeked_;
}

Token Lexer::expect(TokenKind kind, const std::string& what) {
  const Token& t = peek();
  if (t.kind != kind) fail(t, what);
  return next();
}

Token Lexer::expect_symbol(char c) {
  const Token& t = peek();
  if (t.kind != TokenKind::Symbol || t.text[0] != c) fail(t, std::string("`") + c + "`");
  return next();
}

bool Lexer::accept_symbol(char c) {
  const Token& t = peek();
  if (t.kind == TokenKind::Symbol && t.text[0] == c) {
    next();
    return true;
  }
  return false;
}

void Lexer::skip_space_and_comments() {
  auto advance = [this] {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  };
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance();
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
      while (pos_ < text_.size() && text_[pos_] != '\n') advance();
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
      SourceLocation start = here();
      advance();
      advance();
      while (pos_ < text_.size() && !(text_[pos_] == '*' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/')) {
        advance();
      }
      if (pos_ >= text_.size()) throw InputError(start, "expected `*/` to close this comment, found end of file");
      advance();
      advance();
    } else {
      return;
    }
  }
}

Token Lexer::scan() {
  skip_space_and_comments();
  Token t;
  t.where = here();
  if (pos_ >= text_.size()) return t;  // End
  const size_t start = pos_;
  const char c = text_[pos_];
  if (is_ident_start(c)) {
    while (pos_ < text_.size() && is_ident_char(text_[pos_])) take();
    t.kind = TokenKind::Identifier;
    t.text = text_.substr(start, pos_ - start);
  } else if (is_digit(c) || ((c == '-' || c == '+' || c == '.') && pos_ + 1 < text_.size() &&
                             (is_digit(text_[pos_ + 1]) || (text_[pos_ + 1] == '.' && c != '.')))) {
    scan_number(t);
  } else if (c == '"' || c == '\'') {
    scan_quoted(t);
  } else if (c == '#') {
    take();
    while (pos_ < text_.size() && is_ident_char(text_[pos_])) take();
    t.kind = TokenKind::Label;
    t.text = text_.substr(start + 1, pos_ - start - 1);
    if (t.text.empty()) throw InputError(t.where, "expected a context name after `#`, found " + quoted(text_.substr(pos_, 1)));
  } else if (std::string("{}[]();=,").find(c) != std::string::npos) {
    take();
    t.kind = TokenKind::Symbol;
    t.text = std::string(1, c);
  } else {
    take();  // so that a reader that goes on after the error does not meet it again
    throw InputError(t.where, "expected a name, number, string or punctuation, found character " +
                                  quoted(std::string(1, c)));
  }
  return t;
}

void Lexer::take() {
  ++pos_;
  ++column_;
}

// digits with an optional sign, point and exponent
void Lexer::scan_number(Token& t) {
  const size_t start = pos_;
  take();
  while (pos_ < text_.size() && (is_digit(text_[pos_]) || text_[pos_] == '.')) take();
  if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
    take();
    if (pos_ < text_.size() && (text_[pos_] == '-' || text_[pos_] == '+')) take();
    while (pos_ < text_.size() && is_digit(text_[pos_])) take();
  }
  t.kind = TokenKind::Number;
  t.text = text_.substr(start, pos_ - start);
  // a number glued to letters (`1.5x`) is a typo, not two tokens
  if (pos_ < text_.size() && is_ident_char(text_[pos_])) {
    while (pos_ < text_.size() && is_ident_char(text_[pos_])) take();
    throw InputError(t.where, "expected a number, found " + quoted(text_.substr(start, pos_ - start)));
  }
}

// a "string" or a 'c'haracter on one line, with \n, \t and \<char> escapes
void Lexer::scan_quoted(Token& t) {
  const char close = text_[pos_];
  take();
  std::string value;
  while (true) {
    if (pos_ >= text_.size() || text_[pos_] == '\n') {
      throw InputError(t.where, std::string("expected a closing ") + close + " for this " +
                                    (close == '"' ? "string" : "character") + ", found end of line");
    }
    const char d = text_[pos_];
    take();
    if (d == close) break;
    // a backslash before the newline would hide it from the line count: the string is unclosed
    if (d == '\\' && pos_ < text_.size() && text_[pos_] != '\n') {
      const char e = text_[pos_];
      take();
      value += e == 'n' ? '\n' : e == 't' ? '\t' : e;
    } else {
      value += d;
    }
  }
  t.kind = close == '"' ? TokenKind::String : TokenKind::Char;
  t.text = value;
  if (t.kind == TokenKind::Char && value.size() != 1) {
    throw InputError(t.where, "expected one character between single quotes, found " +
                                  (value.empty() ? std::string("none") : quoted(value)));
  }
}

}  // namespace d2k
