; The stacking goal, as a PDDL (:goal ...) section that problem files embed:
; the tower tablem - whiteB - greenB - blueB, bottom to top.
(:goal (and (under whiteb tablem) (on tablem whiteb)
            (under greenb whiteb) (on whiteb greenb)
            (under blueb greenb) (on greenb blueb)))
