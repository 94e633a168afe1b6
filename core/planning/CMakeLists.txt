target_sources(octamp_planning PRIVATE ground_task.cpp axiom_evaluator.cpp normalizer.cpp grounder.cpp
               grounder_fixpoint.cpp successor_generator.cpp relaxation.cpp heuristics.cpp lmcut.cpp search.cpp
               plan_validator.cpp planner.cpp)
