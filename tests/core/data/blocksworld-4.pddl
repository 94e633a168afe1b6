; Sussman-style: c on a, b on the table; goal a-b-c tower plus d moved.
(define (problem bw-4)
  (:domain blocksworld)
  (:objects a b c d - block)
  (:init (on c a) (ontable a) (ontable b) (on d b) (clear c) (clear d) (handempty))
  (:goal (and (on a b) (on b c) (on c d))))
