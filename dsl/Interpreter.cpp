#include "dsl/Interpreter.h"

#include "dsl/Builtins.h"
#include "dsl/Verifier.h"

#include <array>
#include <bit>
#include <cmath>
#include <vector>

namespace ails::dsl {
namespace {

// Every value in 8 bytes: ints, bools (0/1), customers and routes in i; floats in f.
union Value {
  std::int64_t i;
  double f;
};
Value ofInt(std::int64_t v) {
  Value x;
  x.i = v;
  return x;
}
Value ofFloat(double v) {
  Value x;
  x.f = v;
  return x;
}

enum class Flow { Normal, Break, Continue, Return, Fault };

class Run {
 public:
  Run(const Program& program, RhContext& ctx) : program_(program), ctx_(ctx), slots_(program.slotTypes.size()) {
    slots_[0].i = ctx.omega;
    for (std::size_t p = 0; p < program.params.size(); ++p) {
      const ParamValue v = ctx.params[p];
      slots_[program.params[p].slot] = program.params[p].type == Type::Int ? ofInt(v.asInt()) : ofFloat(v.asFloat());
    }
  }

  void run() { block(program_.body); }

 private:
  bool failed() const { return ctx_.status != 0; }
  void raise(RuntimeStatus status, int site) { fault(ctx_, status, site); }

  // Charges one back edge of `loop` (FuelCost.h); false when the budget is gone.
  bool burn(const Stmt& loop) {
    ctx_.fuel -= loop.fuelCost;
    if (ctx_.fuel < 0) {
      ctx_.fuel = 0;
      raise(RuntimeStatus::FuelExhausted, loop.site);
      return false;
    }
    return true;
  }

  Flow block(const Block& statements) {
    for (const auto& s : statements) {
      const Flow f = statement(*s);
      if (f != Flow::Normal) return f;
    }
    return Flow::Normal;
  }

  // The body's flow seen from its loop: whether the loop goes on.
  static bool continues(Flow f, Flow& out) {
    if (f == Flow::Break) return false;
    if (f == Flow::Return || f == Flow::Fault) {
      out = f;
      return false;
    }
    return true;
  }

  Flow statement(const Stmt& s) {
    switch (s.kind) {
      case Stmt::Kind::Let:
      case Stmt::Kind::Assign: {
        if (s.kind == Stmt::Kind::Let && isArray(program_.slotTypes[s.slot])) {
          const Value init = eval(*s.value->args[0]);
          if (failed()) return Flow::Fault;
          const auto bits = std::bit_cast<std::uint64_t>(init.i);
          if (isRouteArray(program_.slotTypes[s.slot]))
            ails_rh_fill_routes(&ctx_, program_.arrayIndexOfSlot[s.slot], bits);
          else
            ails_rh_fill(&ctx_, program_.arrayIndexOfSlot[s.slot], bits);
          return Flow::Normal;
        }
        const Value v = eval(*s.value);
        if (failed()) return Flow::Fault;
        slots_[s.slot] = s.kind == Stmt::Kind::Let ? v : combine(s.op, program_.slotTypes[s.slot], slots_[s.slot], v);
        return Flow::Normal;
      }
      case Stmt::Kind::IndexAssign: {
        const Value index = eval(*s.index);
        if (failed()) return Flow::Fault;
        const Value v = eval(*s.value);
        if (failed()) return Flow::Fault;
        if (index.i < 0 || index.i >= indexBound(program_.slotTypes[s.slot])) {
          raise(RuntimeStatus::IndexOutOfRange, s.site);
          return Flow::Fault;
        }
        std::uint64_t* cell = ctx_.arrays[arrayIndex(s.slot)] + index.i;
        const Type element = elementType(program_.slotTypes[s.slot]);
        Value old;
        old.i = static_cast<std::int64_t>(*cell);
        const Value result = combine(s.op, element, old, v);
        *cell = static_cast<std::uint64_t>(result.i);
        return Flow::Normal;
      }
      case Stmt::Kind::Call: eval(*s.value); return failed() ? Flow::Fault : Flow::Normal;
      case Stmt::Kind::If: {
        const Value c = eval(*s.value);
        if (failed()) return Flow::Fault;
        return block(c.i ? s.body : s.elseBody);
      }
      case Stmt::Kind::While: {
        Flow out = Flow::Normal;
        while (true) {
          const Value c = eval(*s.value);
          if (failed()) return Flow::Fault;
          if (!c.i) break;
          if (!continues(block(s.body), out)) break;
          if (!burn(s)) return Flow::Fault;
        }
        return out;
      }
      case Stmt::Kind::For: return forLoop(s);
      case Stmt::Kind::Break: return Flow::Break;
      case Stmt::Kind::Continue: return Flow::Continue;
      case Stmt::Kind::Return:
        if (s.value) {
          const Value v = eval(*s.value);
          if (failed()) return Flow::Fault;
          slots_[s.slot] = v;
        }
        return Flow::Return;
    }
    return Flow::Normal;
  }

  // One pass of a for loop with its variable at `value`, then the back edge.
  // False when the loop ends here; `out` is then the flow to pass on.
  bool iteration(const Stmt& s, std::int64_t value, Flow& out) {
    slots_[s.slot].i = value;
    if (!continues(block(s.body), out)) return false;
    if (burn(s)) return true;
    out = Flow::Fault;
    return false;
  }

  Flow forLoop(const Stmt& s) {
    Flow out = Flow::Normal;
    switch (s.loopSource) {
      case LoopSource::Neighbours: {
        const std::int64_t centre = eval(*s.loopArgs[0]).i;
        if (failed()) return Flow::Fault;
        const std::int32_t* row = ctx_.neighbours + centre * ctx_.k;
        for (std::int64_t i = 0; i < ctx_.k; ++i) {
          if (!iteration(s, row[i], out)) break;
        }
        return out;
      }
      case LoopSource::Customers:
        for (std::int64_t c = 1; c <= ctx_.numCustomers; ++c) {
          if (!iteration(s, c, out)) break;
        }
        return out;
      case LoopSource::RouteCustomers: {
        const std::int64_t route = eval(*s.loopArgs[0]).i;
        if (failed()) return Flow::Fault;
        for (std::int64_t c = ctx_.routeFirst[route]; c != 0; c = ctx_.succ[c]) {
          if (!iteration(s, c, out)) break;
        }
        return out;
      }
      case LoopSource::Range: {
        const std::int64_t lo = eval(*s.loopArgs[0]).i;
        if (failed()) return Flow::Fault;
        const std::int64_t hi = eval(*s.loopArgs[1]).i;
        if (failed()) return Flow::Fault;
        for (std::int64_t i = lo; i < hi; ++i) {
          if (!iteration(s, i, out)) break;
        }
        return out;
      }
    }
    return out;
  }

  // `old op v` for the assignment operators, in the target's type.
  static Value combine(TokenKind op, Type type, Value old, Value v) {
    if (op == TokenKind::Assign) return v;
    const TokenKind binary = op == TokenKind::PlusAssign    ? TokenKind::Plus
                             : op == TokenKind::MinusAssign ? TokenKind::Minus
                             : op == TokenKind::StarAssign  ? TokenKind::Star
                                                            : TokenKind::Slash;
    return arithmetic(binary, type, old, v);
  }

  static Value arithmetic(TokenKind op, Type type, Value a, Value b) {
    if (type == Type::Float) {
      switch (op) {
        case TokenKind::Plus: return ofFloat(a.f + b.f);
        case TokenKind::Minus: return ofFloat(a.f - b.f);
        case TokenKind::Star: return ofFloat(a.f * b.f);
        default: return ofFloat(a.f / b.f);
      }
    }
    const auto ua = static_cast<std::uint64_t>(a.i), ub = static_cast<std::uint64_t>(b.i);
    switch (op) {
      case TokenKind::Plus: return ofInt(static_cast<std::int64_t>(ua + ub));
      case TokenKind::Minus: return ofInt(static_cast<std::int64_t>(ua - ub));
      case TokenKind::Star: return ofInt(static_cast<std::int64_t>(ua * ub));
      case TokenKind::Slash: return ofInt(wrappingDiv(a.i, b.i));
      default: return ofInt(wrappingRem(a.i, b.i));
    }
  }

  static bool compare(TokenKind op, Type type, Value a, Value b) {
    if (type == Type::Float) {
      switch (op) {
        case TokenKind::Equal: return a.f == b.f;
        case TokenKind::NotEqual: return a.f != b.f;
        case TokenKind::Less: return a.f < b.f;
        case TokenKind::LessEqual: return a.f <= b.f;
        case TokenKind::Greater: return a.f > b.f;
        default: return a.f >= b.f;
      }
    }
    switch (op) {
      case TokenKind::Equal: return a.i == b.i;
      case TokenKind::NotEqual: return a.i != b.i;
      case TokenKind::Less: return a.i < b.i;
      case TokenKind::LessEqual: return a.i <= b.i;
      case TokenKind::Greater: return a.i > b.i;
      default: return a.i >= b.i;
    }
  }

  // Evaluates `e`; after a fault the value is meaningless and failed() is true.
  Value eval(const Expr& e) {
    switch (e.kind) {
      case Expr::Kind::IntLiteral: return ofInt(e.intValue);
      case Expr::Kind::FloatLiteral: return ofFloat(e.floatValue);
      case Expr::Kind::BoolLiteral: return ofInt(e.boolValue);
      case Expr::Kind::Variable: return slots_[e.slot];
      case Expr::Kind::ToFloat: return ofFloat(static_cast<double>(eval(*e.args[0]).i));
      case Expr::Kind::Negate: {
        const Value v = eval(*e.args[0]);
        return e.type == Type::Float ? ofFloat(-v.f)
                                     : ofInt(static_cast<std::int64_t>(0ULL - static_cast<std::uint64_t>(v.i)));
      }
      case Expr::Kind::Not: return ofInt(!eval(*e.args[0]).i);
      case Expr::Kind::And: {
        const Value a = eval(*e.args[0]);
        if (!a.i || failed()) return ofInt(0);
        return ofInt(eval(*e.args[1]).i != 0);
      }
      case Expr::Kind::Or: {
        const Value a = eval(*e.args[0]);
        if (a.i || failed()) return ofInt(1);
        return ofInt(eval(*e.args[1]).i != 0);
      }
      case Expr::Kind::Binary: {
        const Value a = eval(*e.args[0]);
        if (failed()) return a;
        const Value b = eval(*e.args[1]);
        if (e.type == Type::Bool) return ofInt(compare(e.op, e.operandType, a, b));
        return arithmetic(e.op, e.operandType, a, b);
      }
      case Expr::Kind::Index: {
        const Value index = eval(*e.args[1]);
        if (failed()) return index;
        if (index.i < 0 || index.i >= indexBound(e.args[0]->type)) {
          raise(RuntimeStatus::IndexOutOfRange, e.site);
          return ofInt(0);
        }
        return ofInt(static_cast<std::int64_t>(ctx_.arrays[arrayIndex(e.args[0]->slot)][index.i]));
      }
      case Expr::Kind::Call: return call(e);
      case Expr::Kind::HelperCall: return helperCall(e);
    }
    return ofInt(0);
  }

  std::int64_t indexBound(Type array) const { return isRouteArray(array) ? ctx_.numRoutes : ctx_.numNodes; }
  // A declared array's index, or for a helper's array parameter the index of
  // the array it names in this call.
  int arrayIndex(int slot) const {
    const int declared = program_.arrayIndexOfSlot[slot];
    return declared >= 0 ? declared : static_cast<int>(slots_[slot].i);
  }

  // Every argument is evaluated before any is bound: one may call the same helper.
  Value helperCall(const Expr& e) {
    const Helper& h = program_.helpers[e.helper];
    std::array<Value, kMaxHelperParams> values{};
    for (std::size_t i = 0; i < h.params.size(); ++i) {
      if (isArray(h.params[i].type)) {
        values[i] = ofInt(arrayIndex(e.args[i]->slot));
        continue;
      }
      values[i] = eval(*e.args[i]);
      if (failed()) return ofInt(0);
    }
    for (std::size_t i = 0; i < h.params.size(); ++i) slots_[h.params[i].slot] = values[i];
    if (block(h.body) == Flow::Fault) return ofInt(0);
    return h.resultSlot >= 0 ? slots_[h.resultSlot] : ofInt(0);
  }

  Value call(const Expr& e) {
    if (e.builtin == BuiltinId::Fill) {
      const Value v = eval(*e.args[1]);
      if (failed()) return v;
      const Expr& array = *e.args[0];
      ails_rh_fill_array(&ctx_, arrayIndex(array.slot), std::bit_cast<std::uint64_t>(v.i), isRouteArray(array.type),
                         e.site);
      return ofInt(0);
    }
    Value a{}, b{};
    if (!e.args.empty()) {
      a = eval(*e.args[0]);
      if (failed()) return a;
    }
    if (e.args.size() > 1) {
      b = eval(*e.args[1]);
      if (failed()) return b;
    }
    RhContext& c = ctx_;
    switch (e.builtin) {
      case BuiltinId::NumCustomers: return ofInt(c.numCustomers);
      case BuiltinId::NumRoutes: return ofInt(c.numRoutes);
      case BuiltinId::Capacity: return ofFloat(c.capacity);
      case BuiltinId::Dist:
        return ofFloat(c.dist ? c.dist[a.i * c.numNodes + b.i] : ails_rh_dist_computed(&c, a.i, b.i));
      case BuiltinId::Demand: return ofFloat(c.demand[a.i]);
      case BuiltinId::X: return ofFloat(c.xs ? c.xs[a.i] : 0.0);
      case BuiltinId::Y: return ofFloat(c.ys ? c.ys[a.i] : 0.0);
      case BuiltinId::Depot: return ofInt(0);
      case BuiltinId::IsDepot: return ofInt(a.i == 0);
      case BuiltinId::RouteOf:
      case BuiltinId::Next:
      case BuiltinId::Prev:
        if (a.i == 0) {
          raise(RuntimeStatus::DepotHasNoRoute, e.site);
          return ofInt(0);
        }
        return ofInt(e.builtin == BuiltinId::RouteOf ? c.routeOf[a.i]
                     : e.builtin == BuiltinId::Next  ? c.succ[a.i]
                                                     : c.pred[a.i]);
      case BuiltinId::First: return ofInt(c.routeFirst[a.i]);
      case BuiltinId::Position:
        if (a.i == 0) {
          raise(RuntimeStatus::DepotHasNoRoute, e.site);
          return ofInt(0);
        }
        return ofInt(c.position[a.i]);
      case BuiltinId::RouteCentroidX:
      case BuiltinId::RouteCentroidY:
        return ofFloat(ails_rh_route_centroid(&c, a.i, e.builtin == BuiltinId::RouteCentroidY, e.site));
      case BuiltinId::RandomUnselected: return ofInt(ails_rh_random_unselected(&c, e.site));
      case BuiltinId::RouteLoad: return ofFloat(c.routeLoad[a.i]);
      case BuiltinId::RouteSize: return ofInt(c.routeSize[a.i]);
      case BuiltinId::AvgRouteSize:
        return ofFloat(static_cast<double>(c.numCustomers) / static_cast<double>(c.numRoutes));
      case BuiltinId::Neighbour:
        if (b.i < 0 || b.i >= c.k) {
          raise(RuntimeStatus::BadNeighbourIndex, e.site);
          return ofInt(0);
        }
        return ofInt(c.neighbours[a.i * c.k + b.i]);
      case BuiltinId::NumNeighbours: return ofInt(c.k);
      case BuiltinId::RandomCustomer: return ofInt(1 + ails_rh_random_below(&c, c.numCustomers));
      case BuiltinId::RandomInt: return ofInt(ails_rh_random_int(&c, a.i, b.i, e.site));
      case BuiltinId::RandomFloat: return ofFloat(ails_rh_random_float(&c));
      case BuiltinId::RandomRoute: return ofInt(ails_rh_random_below(&c, c.numRoutes));
      case BuiltinId::Select: return ofInt(selectCustomer(c, a.i));
      case BuiltinId::Selected: return ofInt(c.selectedStamp[a.i] == c.stamp);
      case BuiltinId::Count: return ofInt(c.count);
      case BuiltinId::Offer: ails_rh_offer(&c, a.i, b.f, e.site); return ofInt(0);
      case BuiltinId::SelectBest: return ofInt(ails_rh_select_best(&c, a.i));
      case BuiltinId::Min: return e.type == Type::Float ? ofFloat(floatMin(a.f, b.f)) : ofInt(std::min(a.i, b.i));
      case BuiltinId::Max: return e.type == Type::Float ? ofFloat(floatMax(a.f, b.f)) : ofInt(std::max(a.i, b.i));
      case BuiltinId::Abs:
        return e.type == Type::Float
                   ? ofFloat(std::fabs(a.f))
                   : ofInt(a.i < 0 ? static_cast<std::int64_t>(0ULL - static_cast<std::uint64_t>(a.i)) : a.i);
      case BuiltinId::Sqrt: return ofFloat(std::sqrt(a.f));
      case BuiltinId::Exp: return ofFloat(ails_rh_exp(a.f));
      case BuiltinId::Log: return ofFloat(ails_rh_log(a.f));
      case BuiltinId::Pow: return ofFloat(ails_rh_pow(a.f, b.f));
      case BuiltinId::Floor: return ofFloat(ails_rh_floor(a.f));
      case BuiltinId::Ceil: return ofFloat(ails_rh_ceil(a.f));
      case BuiltinId::Atan2: return ofFloat(ails_rh_atan2(a.f, b.f));
      case BuiltinId::Sin: return ofFloat(ails_rh_sin(a.f));
      case BuiltinId::Cos: return ofFloat(ails_rh_cos(a.f));
      case BuiltinId::Tan: return ofFloat(ails_rh_tan(a.f));
      case BuiltinId::Pi: return ofFloat(kPi);
      case BuiltinId::ToInt: return e.args[0]->type == Type::Float ? ofInt(floatToInt(a.f)) : a;
      case BuiltinId::ToFloat: return a;  // the checker made the int operand a float already
      case BuiltinId::ToCustomer:
        if (a.i < 0 || a.i > c.numCustomers) {
          raise(RuntimeStatus::BadCustomer, e.site);
          return ofInt(0);
        }
        return a;
      case BuiltinId::ToRoute:
        if (a.i < 0 || a.i >= c.numRoutes) {
          raise(RuntimeStatus::BadRoute, e.site);
          return ofInt(0);
        }
        return a;
      case BuiltinId::Array:
      case BuiltinId::RouteArray: return a;  // handled by the let
      case BuiltinId::Fill: return a;        // handled above
    }
    return ofInt(0);
  }

  const Program& program_;
  RhContext& ctx_;
  std::vector<Value> slots_;
};

class InterpretedHeuristic : public Executable {
 public:
  explicit InterpretedHeuristic(std::shared_ptr<const CheckedProgram> program) : program_(std::move(program)) {}
  void run(RhContext& ctx) override { Run(program_->program, ctx).run(); }

 private:
  std::shared_ptr<const CheckedProgram> program_;
};

}  // namespace

std::unique_ptr<Executable> makeInterpreter(std::shared_ptr<const CheckedProgram> program) {
  return std::make_unique<InterpretedHeuristic>(std::move(program));
}

}  // namespace ails::dsl
