; The pouring goal, as a PDDL (:goal ...) section that problem files embed: whiteC upright
; on tablem with water in it; the bottle upright on tabler, covered by redC upside down.
(:goal (and (under whitec tablem) (on tablem whitec) (in whitec water)
            (under bottle tabler) (on tabler bottle)
            (on bottle redc) (on redc bottle) (in redc bottle)))
