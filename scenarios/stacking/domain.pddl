; Stacking domain of octamp, after Table I of the paper.
; Object-centered predicates: (on X Y) = Y touches X's top side (X's own +z),
; (under X Y) = Y touches X's bottom side, (in X Y) = Y is inside X.
; The abstract object `air` stands for "nothing touches that side"; `hand` is the gripper.
; Types keep table parts, air and hand from ever being moved: only boxes are picked.
; Table I's preconditions are kept verbatim; the one added inequality only stops the
; grounder from building box-on-itself actions that no reachable state enables.
(define (domain stacking)
  (:requirements :strips :typing :equality)
  (:types physical abstract - object
          support - physical
          box tablepart - support
          nothing gripper - abstract)
  (:constants air - nothing
              hand - gripper)
  (:predicates (on ?x - object ?y - object)
               (under ?x - object ?y - object)
               (in ?x - object ?y - object))

  ; Pick ?obj1 from its top side while it stands on ?obj2 (Table I, verbatim semantics).
  (:action pick-top
    :parameters (?obj1 - box ?obj2 - support)
    :precondition (and (on ?obj1 air)
                       (under ?obj1 ?obj2)
                       (on ?obj2 ?obj1)
                       (in hand air)
                       (not (= ?obj1 ?obj2)))
    :effect (and (on ?obj1 hand)
                 (under ?obj1 air)
                 (on ?obj2 air)
                 (in hand ?obj1)
                 (not (on ?obj1 air))
                 (not (under ?obj1 ?obj2))
                 (not (on ?obj2 ?obj1))
                 (not (in hand air))))

  ; Place ?obj1, held from its top side, onto the free top side of ?obj2 (Table I).
  (:action place-top
    :parameters (?obj1 - box ?obj2 - support)
    :precondition (and (on ?obj1 hand)
                       (under ?obj1 air)
                       (on ?obj2 air)
                       (in hand ?obj1)
                       (not (= ?obj1 ?obj2)))
    :effect (and (on ?obj1 air)
                 (under ?obj1 ?obj2)
                 (on ?obj2 ?obj1)
                 (in hand air)
                 (not (on ?obj1 hand))
                 (not (under ?obj1 air))
                 (not (on ?obj2 air))
                 (not (in hand ?obj1)))))
