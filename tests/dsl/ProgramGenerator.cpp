#include "tests/dsl/ProgramGenerator.h"

#include "solver/Random.h"

#include <vector>

namespace ails::test {
namespace {

enum class T { Int, Float, Bool, Customer, Route };

struct Var {
  std::string name;
  T type;
  bool mutableVar;
};

struct ArrayVar {
  std::string name;
  T element;
  bool perRoute;  // route_array(init)
};

class SeededChoices : public GeneratorChoices {
 public:
  explicit SeededChoices(std::uint64_t seed) : random_(seed) {}
  int below(int bound) override { return random_.below(bound); }

 private:
  solver::Random random_;
};

class Generator {
 public:
  explicit Generator(GeneratorChoices& choices) : random_(choices) {}

  std::string run() {
    const int arrays = random_.below(3);
    std::vector<T> elements;
    for (int a = 0; a < arrays; ++a) elements.push_back(static_cast<T>(random_.below(3)));
    const int helpers = random_.below(4);
    for (int h = 0; h < helpers; ++h) helper(h, elements);
    out_ += "ruin generated(p_float: float = 1.5, p_int: int = 3) {\n";
    vars_.push_back({"omega", T::Int, false});
    vars_.push_back({"p_float", T::Float, false});
    vars_.push_back({"p_int", T::Int, false});
    for (int a = 0; a < arrays; ++a) {
      const std::string name = "arr" + std::to_string(a);
      line(1, "let " + name + " = array(" + literal(elements[a]) + ")");
      arrays_.push_back({name, elements[a], false});
    }
    const int routeArrays = random_.below(2);
    for (int a = 0; a < routeArrays; ++a) {
      const T element = static_cast<T>(random_.below(3));
      const std::string name = "per_route" + std::to_string(a);
      line(1, "let " + name + " = route_array(" + literal(element) + ")");
      arrays_.push_back({name, element, true});
    }
    const int statements = 2 + random_.below(6);
    for (int i = 0; i < statements; ++i) statement(1);
    // Most programs also fill the selection, so that selections are compared
    // on more than a handful of customers.
    if (random_.below(3) > 0) {
      line(1, "let guard = 0");
      line(1, "while count() < omega and guard < 3 * num_customers() {");
      line(2, "select(random_customer())");
      line(2, "guard += 1");
      line(1, "}");
    }
    out_ += "}\n";
    return out_;
  }

 private:
  struct HelperInfo {
    std::string name;
    std::vector<T> params;  // scalars
    int arrayParam = -1;    // an array parameter last, of this element type
    bool hasResult = false;
    T result = T::Int;
  };

  static const char* typeText(T t) {
    static const char* const names[] = {"int", "float", "bool", "customer", "route"};
    return names[static_cast<int>(t)];
  }

  // `fn hN(...) [-> type] { ... }`: scalar parameters (assigned to, sometimes),
  // maybe an array parameter of an element type the ruin block declares, a
  // body of random statements that may call the helpers before it, returns
  // early sometimes and with a result ends with `return value`.
  void helper(int index, const std::vector<T>& elements) {
    HelperInfo h;
    h.name = "h" + std::to_string(index);
    const int params = random_.below(4);
    std::string header = "fn " + h.name + "(";
    vars_ = {{"omega", T::Int, false}};
    for (int p = 0; p < params; ++p) {
      h.params.push_back(static_cast<T>(random_.below(5)));
      const std::string name = "a" + std::to_string(p);
      header += (p ? ", " : "") + name + ": " + typeText(h.params.back());
      vars_.push_back({name, h.params.back(), true});
    }
    if (!elements.empty() && chance(40)) {
      h.arrayParam = static_cast<int>(elements[random_.below(static_cast<int>(elements.size()))]);
      header += std::string(params ? ", " : "") + "arr: array(" + typeText(static_cast<T>(h.arrayParam)) + ")";
      arrays_ = {{"arr", static_cast<T>(h.arrayParam), false}};
    }
    header += ")";
    h.hasResult = chance(60);
    if (h.hasResult) {
      h.result = static_cast<T>(random_.below(5));
      header += std::string(" -> ") + typeText(h.result);
    }
    line(0, header + " {");
    result_ = h.hasResult ? &h : nullptr;
    const int statements = 1 + random_.below(4);
    for (int i = 0; i < statements; ++i) statement(1);
    if (h.hasResult) line(1, "return " + expr(h.result, 1));
    result_ = nullptr;
    line(0, "}");
    out_ += "\n";
    vars_.clear();
    arrays_.clear();
    helpers_.push_back(std::move(h));
  }

  // A call of a helper already defined, with a result of `type` (or none, for a statement).
  std::string helperCall(const HelperInfo& h, int depth) {
    std::string call = h.name + "(";
    for (std::size_t p = 0; p < h.params.size(); ++p) call += (p ? ", " : "") + expr(h.params[p], depth + 1);
    if (h.arrayParam >= 0) {
      std::vector<std::string> fitting;
      for (const auto& a : arrays_)
        if (static_cast<int>(a.element) == h.arrayParam && !a.perRoute) fitting.push_back(a.name);
      if (fitting.empty()) return "";
      call += std::string(h.params.empty() ? "" : ", ") + fitting[random_.below(static_cast<int>(fitting.size()))];
    }
    return call + ")";
  }
  std::string callReturning(T type, int depth) {
    std::vector<const HelperInfo*> options;
    for (const auto& h : helpers_)
      if (h.hasResult && h.result == type) options.push_back(&h);
    if (options.empty()) return "";
    return helperCall(*options[random_.below(static_cast<int>(options.size()))], depth);
  }

  bool chance(int percent) { return random_.below(100) < percent; }
  void line(int depth, const std::string& text) { out_ += std::string(depth * 4, ' ') + text + "\n"; }
  std::string fresh() { return std::string("v").append(std::to_string(counter_++)); }

  std::string literal(T type) {
    switch (type) {
      case T::Int: return std::to_string(random_.below(7) - 2);
      case T::Float:
        return std::to_string(random_.below(40) - 10).append(".").append(std::to_string(random_.below(10)));
      default: return chance(50) ? "true" : "false";
    }
  }

  const Var* pick(T type, bool mustBeMutable) {
    std::vector<const Var*> options;
    for (const auto& v : vars_)
      if (v.type == type && (!mustBeMutable || v.mutableVar)) options.push_back(&v);
    if (options.empty()) return nullptr;
    return options[random_.below(static_cast<int>(options.size()))];
  }

  std::string index(const ArrayVar& a) {
    return chance(70) ? expr(a.perRoute ? T::Route : T::Customer, 1) : expr(T::Int, 1);
  }
  std::string element(const ArrayVar& a) { return a.name + "[" + index(a) + "]"; }

  std::string expr(T type, int depth) {
    if (depth > 3) return leaf(type);
    if (!helpers_.empty() && chance(8))
      if (std::string call = callReturning(type, depth); !call.empty()) return call;
    const int r = random_.below(100);
    switch (type) {
      case T::Int:
        if (r < 15) return leaf(type);
        if (r < 35)
          return "(" + expr(T::Int, depth + 1) + " " + "+-*/%"[random_.below(5)] + " " + expr(T::Int, depth + 1) + ")";
        if (r < 40) return "count()";
        if (r < 45) return "route_size(" + expr(T::Route, depth + 1) + ")";
        if (r < 50) return "random_int(" + expr(T::Int, depth + 1) + ", " + expr(T::Int, depth + 1) + ")";
        if (r < 55) return "int(" + expr(T::Float, depth + 1) + ")";
        if (r < 60) return "int(" + expr(T::Customer, depth + 1) + ")";
        if (r < 65)
          return std::string(chance(50) ? "min(" : "max(") + expr(T::Int, depth + 1) + ", " + expr(T::Int, depth + 1) +
                 ")";
        if (r < 68) return "abs(" + expr(T::Int, depth + 1) + ")";
        if (r < 71) return "select_best(" + expr(T::Int, depth + 1) + ")";
        if (r < 75) return "-" + expr(T::Int, depth + 1);
        if (r < 80) {
          for (const auto& a : arrays_)
            if (a.element == T::Int) return element(a);
        }
        if (r < 85) return chance(50) ? "num_customers()" : "num_routes()";
        if (r < 88)
          return chance(50) ? "int(" + expr(T::Route, depth + 1) + ")"
                            : "position(" + expr(T::Customer, depth + 1) + ")";
        if (r < 90) return "num_neighbours()";
        return leaf(type);
      case T::Float:
        if (r < 15) return leaf(type);
        if (r < 35)
          return "(" + expr(T::Float, depth + 1) + " " + "+-*/"[random_.below(4)] + " " +
                 expr(chance(70) ? T::Float : T::Int, depth + 1) + ")";
        if (r < 45) return "dist(" + expr(T::Customer, depth + 1) + ", " + expr(T::Customer, depth + 1) + ")";
        if (r < 50) return "demand(" + expr(T::Customer, depth + 1) + ")";
        if (r < 55) return "random_float()";
        if (r < 65) {
          static const char* const unary[] = {"sqrt", "exp",   "log", "floor", "ceil",
                                              "abs",  "float", "sin", "cos",   "tan"};
          const char* f = unary[random_.below(10)];
          return std::string(f) + "(" + expr(std::string(f) == "float" ? T::Int : T::Float, depth + 1) + ")";
        }
        if (r < 70)
          return std::string(chance(50) ? "pow(" : "atan2(") + expr(T::Float, depth + 1) + ", " +
                 expr(T::Float, depth + 1) + ")";
        if (r < 74)
          return std::string(chance(50) ? "min(" : "max(") + expr(T::Float, depth + 1) + ", " +
                 expr(T::Int, depth + 1) + ")";
        if (r < 78) return std::string(chance(50) ? "x(" : "y(") + expr(T::Customer, depth + 1) + ")";
        if (r < 82) {
          static const char* const constants[] = {"capacity()", "avg_route_size()", "pi()"};
          return constants[random_.below(3)];
        }
        if (r < 86) {
          static const char* const ofRoute[] = {"route_load(", "route_centroid_x(", "route_centroid_y("};
          return ofRoute[random_.below(3)] + expr(T::Route, depth + 1) + ")";
        }
        if (r < 92) {
          for (const auto& a : arrays_)
            if (a.element == T::Float) return element(a);
        }
        return "-" + expr(T::Float, depth + 1);
      case T::Bool:
        if (r < 10) return leaf(type);
        if (r < 30) {
          static const char* const ops[] = {"<", "<=", ">", ">=", "==", "!="};
          const T operand = chance(50) ? T::Int : T::Float;
          return expr(operand, depth + 1) + " " + ops[random_.below(6)] + " " + expr(operand, depth + 1);
        }
        if (r < 36) return expr(T::Customer, depth + 1) + (chance(50) ? " == " : " != ") + expr(T::Customer, depth + 1);
        if (r < 40) return expr(T::Route, depth + 1) + " == " + expr(T::Route, depth + 1);
        if (r < 48) return "not " + expr(T::Bool, depth + 1);
        if (r < 60)
          return "(" + expr(T::Bool, depth + 1) + (chance(50) ? " and " : " or ") + expr(T::Bool, depth + 1) + ")";
        if (r < 70) return "selected(" + expr(T::Customer, depth + 1) + ")";
        if (r < 75) return "is_depot(" + expr(T::Customer, depth + 1) + ")";
        if (r < 85) return "select(" + expr(T::Customer, depth + 1) + ")";
        if (r < 92) {
          for (const auto& a : arrays_)
            if (a.element == T::Bool) return element(a);
        }
        return leaf(type);
      case T::Customer:
        if (r < 25) return leaf(type);
        if (r < 40) return chance(75) ? "random_customer()" : "random_unselected()";
        if (r < 50) return std::string(chance(50) ? "next(" : "prev(") + expr(T::Customer, depth + 1) + ")";
        if (r < 60) return "neighbour(" + expr(T::Customer, depth + 1) + ", " + expr(T::Int, depth + 1) + ")";
        if (r < 70) return "customer(" + expr(T::Int, depth + 1) + ")";
        if (r < 80) return "first(" + expr(T::Route, depth + 1) + ")";
        if (r < 83) return "depot()";
        return leaf(type);
      case T::Route:
        if (r < 30) return leaf(type);
        if (r < 60) return "route_of(" + expr(T::Customer, depth + 1) + ")";
        if (r < 80) return "random_route()";
        return "route(" + expr(T::Int, depth + 1) + ")";
    }
    return leaf(type);
  }

  std::string leaf(T type) {
    if (const Var* v = pick(type, false); v && chance(60)) return v->name;
    switch (type) {
      case T::Customer: return chance(80) ? "random_customer()" : "customer(" + std::to_string(random_.below(5)) + ")";
      case T::Route: return "random_route()";
      default: return literal(type);
    }
  }

  void statement(int depth) {
    if (!helpers_.empty() && chance(12))
      if (std::string call = helperCall(helpers_[random_.below(static_cast<int>(helpers_.size()))], 1); !call.empty()) {
        line(depth, call);
        return;
      }
    const int r = random_.below(100);
    if (depth > 3 || r < 20) {
      const T type = static_cast<T>(random_.below(5));
      const std::string name = fresh();
      line(depth, "let " + name + " = " + expr(type, 1));
      vars_.push_back({name, type, true});
      return;
    }
    if (r < 32) {
      const T type = static_cast<T>(random_.below(5));
      if (const Var* v = pick(type, true)) {
        const bool numeric = type == T::Int || type == T::Float;
        const char* op = numeric && chance(40) ? (chance(50) ? " += " : " *= ") : " = ";
        line(depth, v->name + op + expr(type, 1));
        return;
      }
    }
    if (r < 40 && !arrays_.empty()) {
      const ArrayVar& a = arrays_[random_.below(static_cast<int>(arrays_.size()))];
      if (chance(20))
        line(depth, "fill(" + a.name + ", " + expr(a.element, 1) + ")");
      else
        line(depth, element(a) + " = " + expr(a.element, 1));
      return;
    }
    if (r < 50) {
      line(depth, "select(" + expr(T::Customer, 1) + ")");
      return;
    }
    if (r < 55) {
      line(depth, "offer(" + expr(T::Customer, 1) + ", " + expr(T::Float, 1) + ")");
      return;
    }
    if (r < 65) {
      line(depth, "if " + expr(T::Bool, 1) + " {");
      scoped(depth + 1);
      if (chance(50)) {
        line(depth, "} else {");
        scoped(depth + 1);
      }
      line(depth, "}");
      return;
    }
    if (r < 72) {
      line(depth, "while " + expr(T::Bool, 1) + " {");
      ++loops_;
      scoped(depth + 1);
      --loops_;
      line(depth, "}");
      return;
    }
    if (r < 90) {
      static const char* const sources[] = {"neighbours(random_customer())", "customers()",
                                            "route_customers(random_route())", "range(0, 7)"};
      const int s = random_.below(4);
      const std::string name = fresh();
      line(depth, "for " + name + " in " + sources[s] + " {");
      vars_.push_back({name, s == 3 ? T::Int : T::Customer, false});
      ++loops_;
      scoped(depth + 1);
      --loops_;
      vars_.pop_back();
      line(depth, "}");
      return;
    }
    if (loops_ > 0 && r < 96) {
      line(depth, "if " + expr(T::Bool, 2) + " {");
      line(depth + 1, chance(60) ? "break" : "continue");
      line(depth, "}");
      return;
    }
    if (r < 98) {
      line(depth, "if count() >= omega {");
      line(depth + 1, result_ ? "return " + expr(result_->result, 1) : "return");
      line(depth, "}");
      return;
    }

    line(depth, "select_best(" + expr(T::Int, 1) + ")");
  }

  // A block: its declarations go out of scope at its end.
  void scoped(int depth) {
    const std::size_t before = vars_.size();
    const int statements = 1 + random_.below(3);
    for (int i = 0; i < statements; ++i) statement(depth);
    vars_.resize(before);
  }

  GeneratorChoices& random_;
  std::string out_;
  std::vector<Var> vars_;
  std::vector<ArrayVar> arrays_;
  std::vector<HelperInfo> helpers_;     // defined so far: the code being generated may call them
  const HelperInfo* result_ = nullptr;  // the helper with a result whose body is being generated
  int counter_ = 0;
  int loops_ = 0;
};

}  // namespace

std::string generateProgram(std::uint64_t seed) {
  SeededChoices choices(seed);
  return generateProgram(choices);
}

std::string generateProgram(GeneratorChoices& choices) { return Generator(choices).run(); }

}  // namespace ails::test
