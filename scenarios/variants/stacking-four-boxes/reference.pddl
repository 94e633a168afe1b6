; The reference state of the four-box variant: the paper's Table II tower on tablem with the
; fourth box alone on tablel. Written by scripts/gen_variants.py.
(define (problem stacking-four-boxes-reference)
  (:domain stacking)
  (:objects whiteb blueb greenb redb - box
            tablel tablem tabler - tablepart)
  (:init (in hand air)
         (on tabler air)
         (on tablel redb) (under redb tablel) (on redb air)
         (on tablem greenb) (under greenb tablem)
         (on greenb blueb) (under blueb greenb)
         (on blueb whiteb) (under whiteb blueb)
         (on whiteb air))
  (:goal (in hand air)))
