; Pouring domain of octamp: a bottle with water, two cups, three table parts.
; Object-centered predicates only (paper Sec. II-A): (on X Y) = Y touches X's top side (the
; opening of a cup or bottle, X's own +z), (under X Y) = Y touches X's bottom side,
; (side X Y) = Y touches a lateral side of X, (in X Y) = Y is inside X. `air` = nothing
; touches that side, `hand` = the gripper.
; Orientation is never a symbol: an upright cup on tablem is (under c tablem) (on tablem c),
; an upside-down one is (on c tablem) (on tablem c).
; A vessel held by its side touches nothing with its top or bottom, so the representation
; cannot say which way up it is held: turning a cup over is a side grasp of the cup standing
; one way followed by a side placement the other way (pick-side-inverted then place-side, or
; pick-side then place-side-inverted). Which wrist motion that needs is exactly what the
; action context (previous and next action) decides at execution.
; Nesting: with three parts and three objects the table can be full, so an upside-down cup
; may be put on the bottom of another upside-down cup: (under d c) (on c d).
; Covering: a cup upside down over the bottle, its opening on the bottle's top with the
; bottle's neck inside it: (on c b) (on b c) (in c b).
(define (domain pouring)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types physical abstract - object
          tablepart vessel liquid - physical
          bottle cup - vessel
          nothing gripper - abstract)
  (:constants air - nothing
              hand - gripper
              water - liquid)
  (:predicates (on ?x - object ?y - object)
               (under ?x - object ?y - object)
               (side ?x - object ?y - object)
               (in ?x - object ?y - object))

  ; Grasp an upright vessel from its (free) top side.
  (:action pick-top
    :parameters (?x - vessel ?s - tablepart)
    :precondition (and (on ?x air) (under ?x ?s) (on ?s ?x) (side ?x air) (in hand air))
    :effect (and (on ?x hand) (under ?x air) (on ?s air) (in hand ?x)
                 (not (on ?x air)) (not (under ?x ?s)) (not (on ?s ?x)) (not (in hand air))))

  ; Put a vessel held from its top down upright on a free table part.
  (:action place-top
    :parameters (?x - vessel ?s - tablepart)
    :precondition (and (on ?x hand) (under ?x air) (on ?s air) (in hand ?x))
    :effect (and (on ?x air) (under ?x ?s) (on ?s ?x) (in hand air)
                 (not (on ?x hand)) (not (under ?x air)) (not (on ?s air)) (not (in hand ?x))))

  ; Grasp an upside-down cup from its bottom, which faces up.
  (:action pick-bottom
    :parameters (?c - cup ?s - tablepart)
    :precondition (and (under ?c air) (on ?c ?s) (on ?s ?c) (side ?c air) (in hand air))
    :effect (and (under ?c hand) (on ?c air) (on ?s air) (in hand ?c)
                 (not (under ?c air)) (not (on ?c ?s)) (not (on ?s ?c)) (not (in hand air))))

  ; Put a cup held from its bottom down upside down on a free table part.
  (:action place-bottom
    :parameters (?c - cup ?s - tablepart)
    :precondition (and (under ?c hand) (on ?c air) (on ?s air) (in hand ?c))
    :effect (and (under ?c air) (on ?c ?s) (on ?s ?c) (in hand air)
                 (not (under ?c hand)) (not (on ?c air)) (not (on ?s air)) (not (in hand ?c))))

  ; Grasp an upright vessel by its side; its top must be free (a covered bottle is not moved).
  (:action pick-side
    :parameters (?x - vessel ?s - tablepart)
    :precondition (and (side ?x air) (on ?x air) (under ?x ?s) (on ?s ?x) (in hand air))
    :effect (and (side ?x hand) (under ?x air) (on ?s air) (in hand ?x)
                 (not (side ?x air)) (not (under ?x ?s)) (not (on ?s ?x)) (not (in hand air))))

  ; Grasp an upside-down cup by its side (the first half of turning it upright).
  (:action pick-side-inverted
    :parameters (?c - cup ?s - tablepart)
    :precondition (and (side ?c air) (under ?c air) (on ?c ?s) (on ?s ?c) (in hand air))
    :effect (and (side ?c hand) (on ?c air) (on ?s air) (in hand ?c)
                 (not (side ?c air)) (not (on ?c ?s)) (not (on ?s ?c)) (not (in hand air))))

  ; Put a vessel held by its side down upright on a free table part.
  (:action place-side
    :parameters (?x - vessel ?s - tablepart)
    :precondition (and (side ?x hand) (under ?x air) (on ?s air) (in hand ?x))
    :effect (and (side ?x air) (under ?x ?s) (on ?s ?x) (in hand air)
                 (not (side ?x hand)) (not (under ?x air)) (not (on ?s air)) (not (in hand ?x))))

  ; Put a cup held by its side down upside down (turning it over); never with water in it.
  (:action place-side-inverted
    :parameters (?c - cup ?s - tablepart)
    :precondition (and (side ?c hand) (on ?c air) (on ?s air) (in hand ?c) (not (in ?c water)))
    :effect (and (side ?c air) (on ?c ?s) (on ?s ?c) (in hand air)
                 (not (side ?c hand)) (not (on ?c air)) (not (on ?s air)) (not (in hand ?c))))

  ; Put a cup held from its bottom, upside down, onto the up-facing bottom of another
  ; upside-down cup that stands on a table part.
  (:action stack-cup
    :parameters (?c - cup ?d - cup ?s - tablepart)
    :precondition (and (under ?c hand) (on ?c air) (in hand ?c) (under ?d air) (on ?d ?s) (not (= ?c ?d)))
    :effect (and (under ?c air) (on ?c ?d) (under ?d ?c) (in hand air)
                 (not (under ?c hand)) (not (on ?c air)) (not (under ?d air)) (not (in hand ?c))))

  ; Lift an upside-down cup off the cup it is nested on, grasping its bottom.
  (:action unstack-cup
    :parameters (?c - cup ?d - cup)
    :precondition (and (under ?c air) (on ?c ?d) (under ?d ?c) (in hand air))
    :effect (and (under ?c hand) (on ?c air) (under ?d air) (in hand ?c)
                 (not (under ?c air)) (not (on ?c ?d)) (not (under ?d ?c)) (not (in hand air))))

  ; Lift an upside-down cup off the bottle it covers, grasping the cup's bottom.
  (:action uncover
    :parameters (?c - cup ?b - bottle)
    :precondition (and (under ?c air) (on ?c ?b) (on ?b ?c) (in ?c ?b) (in hand air))
    :effect (and (under ?c hand) (on ?c air) (on ?b air) (in hand ?c)
                 (not (under ?c air)) (not (on ?c ?b)) (not (on ?b ?c)) (not (in ?c ?b)) (not (in hand air))))

  ; Cover a standing, uncovered bottle with a cup held from its bottom (opening down).
  (:action cover
    :parameters (?c - cup ?b - bottle ?s - tablepart)
    :precondition (and (under ?c hand) (on ?c air) (in hand ?c) (on ?b air) (under ?b ?s))
    :effect (and (under ?c air) (on ?c ?b) (on ?b ?c) (in ?c ?b) (in hand air)
                 (not (under ?c hand)) (not (on ?c air)) (not (on ?b air)) (not (in hand ?c))))

  ; Pour the bottle's water, bottle held by its side and uncovered, into an upright empty cup
  ; standing on a table part with its top clear.
  (:action pour
    :parameters (?c - cup ?b - bottle ?s - tablepart)
    :precondition (and (side ?b hand) (in hand ?b) (on ?b air) (in ?b water)
                       (under ?c ?s) (on ?c air) (not (in ?c water)))
    :effect (and (in ?c water)
                 (not (in ?b water)))))
