; The reference state of the third-cup variant: the paper's Table II pouring state with the
; third cup upright on tablel. Written by scripts/gen_variants.py.
(define (problem pouring-third-cup-reference)
  (:domain pouring)
  (:objects bottle - bottle
            whitec redc bluec - cup
            tablel tablem tabler - tablepart)
  (:init (in hand air)
         (on tablel bluec) (under bluec tablel) (on bluec air) (side bluec air)
         (on tabler bottle) (under bottle tabler) (side bottle air) (in bottle water)
         (on bottle redc) (on redc bottle) (in redc bottle) (under redc air) (side redc air)
         (on tablem whitec) (on whitec tablem) (under whitec air) (side whitec air))
  (:goal (in hand air)))
