add_library(ails_dsl STATIC
  AstClone.cpp
  Builtins.cpp
  Checker.cpp
  Diagnostics.cpp
  DslRuin.cpp
  Formatter.cpp
  FuelCost.cpp
  Frontend.cpp
  Interpreter.cpp
  Lexer.cpp
  ParamLiteral.cpp
  Parser.cpp
  Reference.cpp
  Runtime.cpp
  Source.cpp
  Types.cpp
  Verifier.cpp
)
ails_public_library(ails_dsl dsl)
target_link_libraries(ails_dsl PUBLIC ails_solver PRIVATE nlohmann_json::nlohmann_json)
