# parser.hpp's readers: the token layer and requirements both files share, the formula reader
# for conditions and effects, then one reader per file kind.
target_sources(octamp_planning PRIVATE ast.cpp lexer.cpp reader.cpp requirements.cpp formula_reader.cpp
               domain_reader.cpp problem_reader.cpp)
