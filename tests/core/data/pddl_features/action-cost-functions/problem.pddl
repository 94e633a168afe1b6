; a-b-d costs (4+1)+(4+1) = 10; a-d costs 10+1 = 11; a-c-d costs 2+11 = 13.
(define (problem road-lengths-1) (:domain road-lengths)
  (:objects a b c d - place)
  (:init (at a) (road a b) (road b d) (road a c) (road c d) (road a d)
         (= (road-length a b) 4) (= (road-length b d) 4) (= (road-length a c) 1) (= (road-length c d) 10)
         (= (road-length a d) 10) (= (total-cost) 0))
  (:goal (at d))
  (:metric minimize (total-cost)))
