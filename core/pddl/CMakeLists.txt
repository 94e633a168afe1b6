target_sources(octamp_core PRIVATE ast.cpp lexer.cpp parser.cpp)
