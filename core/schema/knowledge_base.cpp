#include "core/schema/knowledge_base.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <optional>

namespace octamp::schema {

KnowledgeBaseError::KnowledgeBaseError(std::string file, int line, int column, const std::string& cause)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + cause),
      file_(std::move(file)),
      line_(line),
      column_(column),
      cause_(cause) {}

namespace {

constexpr std::string_view kTrue = "TRUE";

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-'; }

struct Token {
  enum class Kind { Name, LParen, RParen, LBracket, RBracket, Comma, Amp, Dot, End };
  Kind kind = Kind::End;
  std::string_view text;
  int line = 1;
  int column = 1;
};

std::string describe(const Token& t) {
  if (t.kind == Token::Kind::End) return "the end of the text";
  return "'" + std::string(t.text) + "'";
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    while (true) {
      skip_space_and_comments();
      Token t;
      t.line = line_;
      t.column = column_;
      if (pos_ >= text_.size()) {
        out.push_back(t);
        return out;
      }
      const char c = text_[pos_];
      if (name_char(c)) {
        const std::size_t begin = pos_;
        while (pos_ < text_.size() && name_char(text_[pos_])) advance();
        t.kind = Token::Kind::Name;
        t.text = text_.substr(begin, pos_ - begin);
        out.push_back(t);
        continue;
      }
      switch (c) {
        case '(': t.kind = Token::Kind::LParen; break;
        case ')': t.kind = Token::Kind::RParen; break;
        case '[': t.kind = Token::Kind::LBracket; break;
        case ']': t.kind = Token::Kind::RBracket; break;
        case ',': t.kind = Token::Kind::Comma; break;
        case '&': t.kind = Token::Kind::Amp; break;
        case '.': t.kind = Token::Kind::Dot; break;
        default: {
          std::string shown = std::isprint(static_cast<unsigned char>(c)) != 0 ? std::string(1, c) : "\\x" + hex(c);
          throw KnowledgeBaseError(file_, line_, column_, "unexpected character '" + shown + "'");
        }
      }
      t.text = text_.substr(pos_, 1);
      advance();
      out.push_back(t);
    }
  }

 private:
  static std::string hex(char c) {
    const char* digits = "0123456789abcdef";
    const auto u = static_cast<unsigned char>(c);
    return {digits[u >> 4], digits[u & 15]};
  }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }
  void skip_space_and_comments() {
    while (pos_ < text_.size()) {
      if (std::isspace(static_cast<unsigned char>(text_[pos_]))) {
        advance();
      } else if (text_[pos_] == '%') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else {
        return;
      }
    }
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

struct ParsedChild {
  std::string head;
  std::vector<Condition> releasers;
  Token where;
};

struct Clause {
  std::string label;
  std::string object;
  std::string head;
  std::vector<ParsedChild> children;
  std::vector<Condition> post;
  Token where;
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, const std::string& file) : tokens_(std::move(tokens)), file_(file) {}

  std::vector<Clause> clauses() {
    std::vector<Clause> out;
    while (peek().kind != Token::Kind::End) out.push_back(clause());
    return out;
  }

  // a single term followed by the end of the text (for canonical_condition)
  Condition lone_term() {
    Condition c = term();
    if (peek().kind != Token::Kind::End) fail(peek(), "expected the end of the condition, found " + describe(peek()));
    return c;
  }

  [[noreturn]] void fail(const Token& at, const std::string& cause) const {
    throw KnowledgeBaseError(file_, at.line, at.column, cause);
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  const Token& next() {
    const Token& t = tokens_[pos_];
    if (t.kind != Token::Kind::End) ++pos_;
    return t;
  }
  const Token& expect(Token::Kind kind, const char* what, const char* context) {
    if (peek().kind != kind) fail(peek(), std::string("expected ") + what + " " + context + ", found " + describe(peek()));
    return next();
  }
  std::string_view name(const char* context) {
    const Token& t = expect(Token::Kind::Name, "a name", context);
    if (t.text == kTrue) fail(t, std::string("TRUE is reserved and cannot be used as a name ") + context);
    return t.text;
  }

  Clause clause() {
    Clause c;
    c.where = peek();
    const Token& kw = expect(Token::Kind::Name, "'schema'", "at the start of a clause");
    if (kw.text != "schema") fail(kw, "expected 'schema' at the start of a clause, found " + describe(kw));
    expect(Token::Kind::LParen, "'('", "after 'schema'");
    c.where = peek();
    head(c.label, c.object, "as the node of a clause");
    c.head = c.object.empty() ? c.label : c.label + "(" + c.object + ")";
    expect(Token::Kind::Comma, "','", "after the node name");
    expect(Token::Kind::LBracket, "'['", "opening the child list");
    if (peek().kind != Token::Kind::RBracket) {
      c.children.push_back(child());
      while (peek().kind == Token::Kind::Comma) {
        next();
        c.children.push_back(child());
      }
    }
    expect(Token::Kind::RBracket, "']' or ','", "in the child list");
    expect(Token::Kind::Comma, "','", "after the child list");
    c.post = conditions("as post-conditions");
    expect(Token::Kind::RParen, "')'", "closing the clause");
    if (peek().kind == Token::Kind::Dot) next();
    return c;
  }

  void head(std::string& label, std::string& object, const char* context) {
    label = std::string(name(context));
    if (peek().kind == Token::Kind::LParen) {
      next();
      object = std::string(name("as the node's object"));
      expect(Token::Kind::RParen, "')'", "after the node's object (a node has one object)");
    }
  }

  ParsedChild child() {
    ParsedChild c;
    expect(Token::Kind::LParen, "'('", "opening a child entry");
    c.where = peek();
    std::string label, object;
    head(label, object, "as a child node");
    c.head = object.empty() ? label : label + "(" + object + ")";
    expect(Token::Kind::Comma, "','", "between a child node and its pre-conditions");
    c.releasers = conditions("as pre-conditions");
    expect(Token::Kind::RParen, "')'", "closing a child entry");
    return c;
  }

  std::vector<Condition> conditions(const char* context) {
    if (peek().kind == Token::Kind::Name && peek().text == kTrue) {
      next();
      if (peek().kind == Token::Kind::Amp) fail(peek(), "TRUE cannot be combined with other conditions");
      return {};
    }
    if (peek().kind != Token::Kind::Name)
      fail(peek(), std::string("expected TRUE or a condition ") + context + ", found " + describe(peek()));
    std::vector<Condition> out{term()};
    while (peek().kind == Token::Kind::Amp) {
      next();
      out.push_back(term());
    }
    return out;
  }

  Condition term() {
    std::string out(name("in a condition"));
    if (peek().kind == Token::Kind::LParen) {
      next();
      out += "(" + term();
      while (peek().kind == Token::Kind::Comma) {
        next();
        out += ", " + term();
      }
      expect(Token::Kind::RParen, "')' or ','", "in a condition's arguments");
      out += ")";
    }
    while (peek().kind == Token::Kind::Dot && pos_ + 1 < tokens_.size() && tokens_[pos_ + 1].kind == Token::Kind::Name) {
      next();
      out += ".";
      out += name("after '.' in a condition");
    }
    return out;
  }

  std::vector<Token> tokens_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

std::string at(const Token& t) { return "line " + std::to_string(t.line); }

Behaviour build(const std::vector<Clause>& clauses, std::size_t index, std::vector<Condition> releasers,
                const std::map<std::string, std::size_t>& by_head, std::vector<bool>& built) {
  const Clause& c = clauses[index];
  built[index] = true;
  Behaviour b;
  b.label = c.label;
  b.object = c.object;
  b.releasers = std::move(releasers);
  b.post_conditions = c.post;
  b.children.reserve(c.children.size());
  for (const auto& child : c.children)
    b.children.push_back(build(clauses, by_head.at(child.head), child.releasers, by_head, built));
  return b;
}

void check_name(std::string_view n, const char* what) {
  if (n.empty() || n == kTrue || !std::all_of(n.begin(), n.end(), name_char))
    throw std::invalid_argument(std::string("knowledge base: ") + what + " '" + std::string(n) +
                                "' is not a valid name ([A-Za-z0-9_-]+, not TRUE)");
}

std::string print_conditions(const std::vector<Condition>& conds) {
  if (conds.empty()) return std::string(kTrue);
  std::string out;
  for (const auto& c : conds) {
    if (canonical_condition(c) != c)
      throw std::invalid_argument("knowledge base: condition '" + c + "' is not in canonical notation ('" +
                                  canonical_condition(c) + "')");
    if (!out.empty()) out += " & ";
    out += c;
  }
  return out;
}

void print_node(const Behaviour& b, std::string& out) {
  check_name(b.label, "node label");
  if (!b.object.empty()) check_name(b.object, "object");
  out += "schema(" + b.head() + ", [";
  for (std::size_t i = 0; i < b.children.size(); ++i) {
    if (i > 0) out += ", ";
    check_name(b.children[i].label, "node label");
    if (!b.children[i].object.empty()) check_name(b.children[i].object, "object");
    out += "(" + b.children[i].head() + ", " + print_conditions(b.children[i].releasers) + ")";
  }
  out += "], " + print_conditions(b.post_conditions) + ")\n";
  for (const auto& c : b.children) print_node(c, out);
}

}  // namespace

std::string print_schema(const Schema& schema) {
  if (!schema.root.releasers.empty())
    throw std::invalid_argument("knowledge base: the root of '" + schema.root.label +
                                "' has pre-conditions, which the notation cannot hold (roots are TRUE)");
  std::string out;
  print_node(schema.root, out);
  return out;
}

std::string print_knowledge_base(std::span<const Schema> schemata) {
  std::string out;
  for (std::size_t i = 0; i < schemata.size(); ++i) {
    if (i > 0) out += "\n";
    out += print_schema(schemata[i]);
  }
  return out;
}

std::vector<Schema> parse_knowledge_base(std::string_view text, const std::string& file) {
  Parser parser(Lexer(text, file).run(), file);
  const std::vector<Clause> clauses = parser.clauses();

  std::map<std::string, std::size_t> by_head;
  for (std::size_t i = 0; i < clauses.size(); ++i) {
    const auto [it, inserted] = by_head.emplace(clauses[i].head, i);
    if (!inserted)
      parser.fail(clauses[i].where, "duplicate clause for '" + clauses[i].head + "' (first at " +
                                        at(clauses[it->second].where) + ")");
  }
  // each node needs a clause and exactly one parent: the knowledge base holds trees
  std::vector<std::optional<std::size_t>> parent(clauses.size());
  for (std::size_t i = 0; i < clauses.size(); ++i) {
    for (const auto& child : clauses[i].children) {
      const auto it = by_head.find(child.head);
      if (it == by_head.end()) parser.fail(child.where, "child '" + child.head + "' has no schema clause");
      if (it->second == i) parser.fail(child.where, "'" + child.head + "' lists itself as a child");
      if (parent[it->second])
        parser.fail(child.where, "'" + child.head + "' is already a child of '" + clauses[*parent[it->second]].head +
                                     "' (" + at(clauses[*parent[it->second]].where) + "); a schema is a tree");
      parent[it->second] = i;
    }
  }
  std::vector<Schema> out;
  std::vector<bool> built(clauses.size(), false);
  for (std::size_t i = 0; i < clauses.size(); ++i)
    if (!parent[i]) out.push_back(Schema{build(clauses, i, {}, by_head, built)});
  for (std::size_t i = 0; i < clauses.size(); ++i)
    if (!built[i]) parser.fail(clauses[i].where, "'" + clauses[i].head + "' is part of a cycle of child links");
  return out;
}

Schema parse_schema(std::string_view text, const std::string& file) {
  auto all = parse_knowledge_base(text, file);
  if (all.size() != 1)
    throw KnowledgeBaseError(file, 1, 1, "expected exactly one schema, found " + std::to_string(all.size()));
  return std::move(all.front());
}

std::vector<Schema> load_knowledge_base(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw KnowledgeBaseError(path, 0, 0, "cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw KnowledgeBaseError(path, 0, 0, "reading the file failed");
  return parse_knowledge_base(text.str(), path);
}

void save_knowledge_base(const std::string& path, std::span<const Schema> schemata) {
  const std::string text = print_knowledge_base(schemata);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("knowledge base '" + path + "': cannot write '" + tmp + "'");
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("knowledge base '" + path + "': writing '" + tmp + "' failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("knowledge base '" + path + "': cannot move '" + tmp + "' into place: " + ec.message());
}

Condition canonical_condition(std::string_view text) {
  static const std::string kFile = "<condition>";
  try {
    Parser parser(Lexer(text, kFile).run(), kFile);
    return parser.lone_term();
  } catch (const KnowledgeBaseError& e) {
    throw std::invalid_argument("condition '" + std::string(text) + "': " + e.cause());
  }
}

Condition condition_from_atom(std::string_view predicate, std::span<const std::string> args, bool negated) {
  std::string out(predicate);
  if (!args.empty()) {
    out += "(";
    for (std::size_t i = 0; i < args.size(); ++i) out += (i > 0 ? ", " : "") + args[i];
    out += ")";
  }
  out = canonical_condition(out);
  return negated ? "not(" + out + ")" : out;
}

}  // namespace octamp::schema
