; The goal asks a block to be on itself: relaxed-unreachable, so provably unsolvable.
(define (problem bw-unsolvable)
  (:domain blocksworld)
  (:objects a b - block)
  (:init (ontable a) (ontable b) (clear a) (clear b) (handempty))
  (:goal (and (on a a))))
