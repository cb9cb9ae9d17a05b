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
target_include_directories(ails_dsl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ails_dsl PUBLIC ails_solver PRIVATE nlohmann_json::nlohmann_json)
