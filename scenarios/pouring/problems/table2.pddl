; The initial state behind the paper's Table II pouring plan (9 steps): the bottle (with
; water) on tabler covered by redC, whiteC upside down on tablem, tablel free, hand empty.
(define (problem pouring-table2)
  (:domain pouring)
  (:objects bottle - bottle
            whitec redc - cup
            tablel tablem tabler - tablepart)
  (:init (in hand air)
         (on tablel air)
         (on tabler bottle) (under bottle tabler) (side bottle air) (in bottle water)
         (on bottle redc) (on redc bottle) (in redc bottle) (under redc air) (side redc air)
         (on tablem whitec) (on whitec tablem) (under whitec air) (side whitec air))
  (:goal (and (under whitec tablem) (on tablem whitec) (in whitec water)
              (under bottle tabler) (on tabler bottle)
              (on bottle redc) (on redc bottle) (in redc bottle))))
