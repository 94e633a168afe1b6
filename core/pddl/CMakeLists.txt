target_sources(octamp_planning PRIVATE ast.cpp lexer.cpp parser.cpp)
