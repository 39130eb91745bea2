# Let go of a door the hand holds open (a self-closing door `open_door` kept open): open the
# hand and back out. The door then closes by itself.
main: ReleaseDoor
trees:
  ReleaseDoor:
    ports:
      retreat_m: { type: float, default: 0.15, description: "how far the hand backs out of the handle (m)" }
    root:
      Sequence:
        - Release: {}
        - Retreat: { distance_m: "{retreat_m}" }
