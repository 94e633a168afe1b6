; The initial state behind the paper's Table II stacking plan (12 steps): the tower
; tablem - greenB - blueB - whiteB, with tablel and tabler free and the hand empty.
(define (problem stacking-table2)
  (:domain stacking)
  (:objects whiteb blueb greenb - box
            tablel tablem tabler - tablepart)
  (:init (in hand air)
         (on tablel air) (on tabler air)
         (on tablem greenb) (under greenb tablem)
         (on greenb blueb) (under blueb greenb)
         (on blueb whiteb) (under whiteb blueb)
         (on whiteb air))
  (:goal (and (under whiteb tablem) (on tablem whiteb)
              (under greenb whiteb) (on whiteb greenb)
              (under blueb greenb) (on greenb blueb))))
