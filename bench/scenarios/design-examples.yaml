# Hand-written episodes in the format of DESIGN.md §5, one or more per task
# domain, on the built-in office world. `sil bench run --scenarios
# bench/scenarios/design-examples.yaml` runs them.
world: office
episodes:
  - id: pds-007
    domain: PDS
    persona: {verbosity: 0.3, formality: 0.6}
    turns:
      - say: "go to the kitchen"
        expect: {pose: {place: kitchen, tol: 0.5}}
      - say: "go there and return here"
        intent: "go to the professor's office and come back to where you are now"
        expect:
          clarify: true
          visits: [professor_office]
          pose: {place: kitchen, tol: 0.5}
      - say: "what was the last location you visited?"
        expect: {answer_any: ["professor"], no_motion: true}
  - id: eif-001
    domain: EIF
    turns:
      - say: "move forward 1.5 meters"
        expect: {pose: {x: 1.5, y: 0.0, tol: 0.1}, clarify: false}
      - say: "turn right 90 degrees"
        expect: {orientation: {deg: -90, tol: 3}, no_motion: false}
  - id: eif-002
    domain: EIF
    turns:
      - say: "go to the professor's office, describe the objects you can see, and then return to the starting point"
        expect: {visits: [professor_office], pose: {place: start, tol: 0.5}}
  - id: miir-001
    domain: MIIR
    turns:
      - say: "when I say patrol now, I mean navigate between the corridor and the kitchen"
        expect: {no_motion: true}
      - say: "turn left 90 degrees"
      - say: "go to the robotics lab"
        expect: {pose: {place: robotics_lab}}
      - say: "patrol now"
        expect: {visits: [corridor, kitchen], pose: {place: kitchen}}
  - id: qor-001
    domain: QOR
    turns:
      - say: "how far is the kitchen from here?"
        expect: {answer_number: {value: 6.9, tol: 0.15}, no_motion: true}
  - id: lpl-001
    domain: LPL
    turns:
      - say: "from now on, when I say quick, I mean move at your fastest speed"
      - say: "turn left"
      - say: "go to the meeting room quick"
        expect: {pose: {place: meeting_room}, speed: {at_least: 0.95}}
