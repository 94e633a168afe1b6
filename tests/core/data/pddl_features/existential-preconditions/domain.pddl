; 'exists' in a precondition: the robot can train only in a room with a heavy box.
(define (domain gym)
  (:requirements :strips :typing :existential-preconditions)
  (:types room box)
  (:predicates (robot-at ?r - room) (in ?b - box ?r - room) (heavy ?b - box) (strong) (door ?a ?b - room))
  (:action move
    :parameters (?a ?b - room)
    :precondition (and (robot-at ?a) (door ?a ?b))
    :effect (and (not (robot-at ?a)) (robot-at ?b)))
  (:action train
    :parameters (?r - room)
    :precondition (and (robot-at ?r) (exists (?b - box) (and (in ?b ?r) (heavy ?b))))
    :effect (strong)))
