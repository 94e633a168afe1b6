; Optimal: fill and feed for each of tom, rex and chimera: 6 steps (nemo is a fish: not fed).
(define (problem either-pets-1) (:domain either-pets)
  (:objects tom - cat nemo - fish chimera - (either fish cat))
  (:init (hungry tom) (hungry rex) (hungry nemo) (hungry chimera))
  (:goal (and (fed tom) (fed rex) (fed chimera))))
