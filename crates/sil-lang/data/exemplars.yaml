# The retrieval parser's shipped exemplar bank (crates/sil-lang/src/retrieval).
#
# Each entry: `say`, ways people ask for one plan skeleton, with markers in
# braces where the values go; `plan`, the skeleton in the plan schema's JSON
# with the same markers as strings; `default_angle: true` where the skeleton
# assumes the documented 90° (left out when the agent asks for the angle).
# Markers: {place} {distance} {angle} {number} {side} {object} {alias}, and
# {place2}, {number2} … for a second one of a kind. Sayings are written as
# the words are read: lower case, no politeness ("please", "could you" are
# dropped from commands before matching), numbers only as markers.
#
# Written per skill from the ways people phrase requests to a mobile robot,
# never from a test set's sentences.

# --- going to a place -------------------------------------------------------
- say:
    - go to {place}
    - head to {place}
    - head over to {place}
    - make your way to {place}
    - make your way over to {place}
    - drive to {place}
    - drive over to {place}
    - take yourself to {place}
    - get yourself to {place}
    - get over to {place}
    - proceed to {place}
    - travel to {place}
    - move to {place}
    - navigate to {place}
    - walk to {place}
    - walk over to {place}
    - roll over to {place}
    - wander over to {place}
    - pop over to {place}
    - run over to {place}
    - go over to {place}
    - go into {place}
    - go inside {place}
    - enter {place}
    - visit {place}
    - swing by {place}
    - stop by {place}
    - drop by {place}
    - make a trip to {place}
    - take a trip to {place}
    - set off for {place}
    - head for {place}
    - head off to {place}
    - go off to {place}
    - set off to {place}
    - run off to {place}
    - head towards {place}
    - go towards {place}
    - relocate to {place}
    - report to {place}
    - i need you in {place}
    - i want you in {place}
    - meet me in {place}
    - meet me at {place}
    - come to {place}
    - off you go to {place}
    - get to {place}
    - reach {place}
    - find your way to {place}
    - you should go to {place}
    - your next stop is {place}
    - destination {place}
    - bring yourself over to {place}
    - move over to {place}
    - scoot over to {place}
    - mosey over to {place}
    - cruise over to {place}
    - go down to {place}
    - go up to {place}
    - go along to {place}
    - go check out {place}
    - go and look at {place}
    - take a look at {place}
    - go visit {place}
    - head on over to {place}
  plan: [{op: navigate, to: "{place}"}]

- say:
    - go back to where you started
    - return to where you started
    - return to the start
    - go back to the start
    - return to your starting point
    - go back to your starting position
    - back to the beginning
    - return to your initial position
    - go back to the starting point
    - head back to the start
    - return to base
    - go back to base
  plan: [{op: navigate, to: {ref: session_start}}]

# --- straight motion ---------------------------------------------------------
- say:
    - move forward {distance}
    - go forward {distance}
    - drive forward {distance}
    - go ahead {distance}
    - drive ahead {distance}
    - move ahead {distance}
    - go straight {distance}
    - drive straight {distance}
    - go straight ahead {distance}
    - advance {distance}
    - proceed forward {distance}
    - roll forward {distance}
    - scoot forward {distance}
    - inch forward {distance}
    - creep forward {distance}
    - step forward {distance}
    - head forward {distance}
    - travel forward {distance}
    - move up {distance}
    - go {distance} forward
    - drive {distance} forward
    - move {distance} ahead
    - go {distance} straight ahead
    - forward {distance}
    - ahead {distance}
    - "{distance} forward"
    - "{distance} ahead"
    - go {distance}
    - drive {distance}
    - move {distance}
    - travel {distance}
    - go on for {distance}
    - keep going for {distance}
    - continue for {distance}
    - continue forward {distance}
    - push forward {distance}
    - nudge forward {distance}
  plan: [{op: forward, distance_m: "{distance}"}]

- say:
    - move back {distance}
    - move backward {distance}
    - move backwards {distance}
    - go backward {distance}
    - go backwards {distance}
    - drive backward {distance}
    - drive backwards {distance}
    - back up {distance}
    - back off {distance}
    - reverse {distance}
    - reverse for {distance}
    - go in reverse {distance}
    - step back {distance}
    - roll back {distance}
    - scoot back {distance}
    - retreat {distance}
    - pull back {distance}
    - back {distance}
    - backwards {distance}
    - "{distance} back"
    - "{distance} backwards"
    - go {distance} back
    - move {distance} backwards
    - reverse {distance} please
  plan: [{op: backward, distance_m: "{distance}"}]

# --- turning -----------------------------------------------------------------
- say:
    - turn {side} {angle}
    - turn {side} by {angle}
    - turn {angle} {side}
    - turn {angle} to the {side}
    - turn {angle} to your {side}
    - turn to the {side} {angle}
    - pivot {side} {angle}
    - pivot {angle} {side}
    - pivot {angle} to your {side}
    - swivel {side} {angle}
    - swivel {angle} to the {side}
    - twist {side} {angle}
    - swing {side} {angle}
    - make a {angle} turn to the {side}
    - do a {angle} turn to the {side}
    - "{angle} to the {side}"
    - turn yourself {angle} {side}
    - veer {side} {angle}
    - go {side} {angle}
  plan: [{op: turn, side: "{side}", angle_deg: "{angle}"}]

# Rotating is a signed rotation: a rotate step may name a side, and its
# angle is counter-clockwise positive from it (REP 103).
- say:
    - rotate {side} {angle}
    - rotate {angle} {side}
    - rotate {angle} to the {side}
    - rotate {side} by {angle}
    - spin {side} {angle}
    - spin {angle} {side}
    - spin {angle} to the {side}
    - rotate yourself {angle} to the {side}
  plan: [{op: rotate, side: "{side}", angle_deg: "{angle}"}]

- say:
    - turn {side}
    - turn to the {side}
    - turn to your {side}
    - hang a {side}
    - take a {side}
    - make a {side}
    - make a {side} turn
    - do a {side} turn
    - face {side}
    - face to the {side}
    - pivot {side}
    - pivot to the {side}
    - swing {side}
    - swivel {side}
    - bear {side}
    - veer {side}
  plan: [{op: turn, side: "{side}", angle_deg: 90}]
  default_angle: true

- say:
    - rotate to the {side}
    - rotate {side}
  plan: [{op: rotate, side: "{side}", angle_deg: 90}]
  default_angle: true

- say:
    - turn around
    - do a u-turn
    - make a u-turn
    - face the other way
    - flip around
    - about face
    - turn yourself around
    - face the opposite direction
    - turn the other way
  plan: [{op: rotate, angle_deg: 180}]

# --- coordinates and objects -------------------------------------------------
- say:
    - go to coordinates {number} {number2}
    - go to the coordinates {number} {number2}
    - drive to coordinates {number} {number2}
    - navigate to coordinates {number} {number2}
    - move to position {number} {number2}
    - go to position {number} {number2}
    - go to the point {number} {number2}
    - drive to the point {number} {number2}
    - head to x {number} y {number2}
    - go to x {number} y {number2}
    - move to x {number} and y {number2}
  plan: [{op: go_to, x: "{number}", y: "{number2}"}]

- say:
    - go to {object}
    - approach {object}
    - go over to {object}
    - move next to {object}
    - drive up to {object}
    - go near {object}
    - get close to {object}
    - get closer to {object}
    - head to {object}
    - go stand by {object}
    - move towards {object}
    - park next to {object}
    - go up to {object}
  plan: [{op: move_to_object, object: "{object}"}]

# --- camera and reports ------------------------------------------------------
- say:
    - take a picture
    - take a photo
    - take a photograph
    - snap a photo
    - snap a picture
    - send me a picture
    - send me a photo
    - send me an image
    - send a picture
    - send a pic
    - capture an image
    - capture a picture
    - grab a shot
    - grab a picture
    - take a snapshot
    - take a shot
    - get me a picture
    - shoot a photo
    - show me a picture
    - show me a photo
  plan: [{op: send_image}]

- say:
    - describe your surroundings
    - describe what is around you
    - describe what you see
    - what do you see
    - what can you see
    - tell me what you see
    - what is around you
    - give me a description of the area
    - tell me about your surroundings
    - what does it look like around you
    - describe the scene
  plan: [{op: describe_surroundings}]

- say:
    - report your coordinates
    - what are your coordinates
    - tell me your coordinates
    - give me your coordinates
    - report your position
    - give me your position
    - what is your position
    - what are your exact coordinates
    - tell me your x and y
  plan: [{op: report_coordinates}]

- say:
    - report your orientation
    - what is your orientation
    - what is your heading
    - report your heading
    - tell me your heading
    - give me your orientation
  plan: [{op: report_orientation}]

- say:
    - stop
    - halt
    - freeze
    - stop moving
    - stop now
    - stand still
    - hold it
    - hold still
    - come to a stop
    - stop there
    - that is enough
    - enough
    - brake
    - stop the robot
  plan: [{op: stop}]

# --- speed ---------------------------------------------------------------
- say:
    - slow down
    - go slower
    - drive slower
    - move slower
    - take it easy
    - reduce your speed
    - reduce speed
    - not so fast
    - easy does it
    - go slowly
    - slower please
    - slow it down
  plan: [{op: set_speed, speed: {mode: slow}}]

- say:
    - speed up
    - go faster
    - drive faster
    - move faster
    - full speed
    - go as fast as you can
    - hurry up
    - maximum speed
    - top speed
    - step on it
    - pick up the pace
  plan: [{op: set_speed, speed: {mode: max}}]

- say:
    - normal speed
    - go at normal speed
    - back to normal speed
    - resume normal speed
    - regular speed
    - your usual speed
  plan: [{op: set_speed, speed: {mode: normal}}]

# --- questions -------------------------------------------------------------
- say:
    - where did you go last
    - what was the last place you visited
    - where were you last
    - which room did you visit last
    - what was your last location
    - where have you just been
  plan: [{op: answer, question: {question: last_location}}]

- say:
    - what did you do last
    - what was your last task
    - what was the last thing you did
    - what did you just do
  plan: [{op: answer, question: {question: last_task}}]

- say:
    - where are you
    - which room are you in
    - where are you now
    - where are you at the moment
    - what room are you in
    - tell me where you are
    - where am i
  plan: [{op: answer, question: {question: where_am_i}}]

- say:
    - which way are you facing
    - what direction are you facing
    - which direction are you pointing
    - which way are you pointing
  plan: [{op: answer, question: {question: facing}}]

- say:
    - what did you see
    - what have you seen
    - what objects did you see
    - what things have you seen
    - what have you spotted so far
  plan: [{op: answer, question: {question: what_seen}}]

- say:
    - what did you see in {place}
    - what was in {place}
    - what objects are in {place}
    - what did you find in {place}
    - what have you seen in {place}
  plan: [{op: answer, question: {question: what_seen, place: "{place}"}}]

- say:
    - where did you see {object}
    - where is {object}
    - where was {object}
    - where can i find {object}
    - where did you spot {object}
  plan: [{op: answer, question: {question: where_seen, object: "{object}"}}]

- say:
    - was there {object} in {place}
    - did you see {object} in {place}
    - is there {object} in {place}
    - did you spot {object} in {place}
    - have you seen {object} in {place}
  plan: [{op: answer, question: {question: was_there, object: "{object}", place: "{place}"}}]

- say:
    - how far is {place}
    - how far away is {place}
    - what is the distance to {place}
    - how far is it to {place}
    - how many meters to {place}
  plan: [{op: answer, question: {question: how_far, to: "{place}"}}]

- say:
    - how long to get to {place}
    - how long would it take to reach {place}
    - how much time to get to {place}
    - how long does it take to go to {place}
  plan: [{op: answer, question: {question: how_long, to: "{place}"}}]

- say:
    - what can you see from {place}
    - which rooms are visible from {place}
    - what rooms could you see from {place}
    - which places can be seen from {place}
  plan: [{op: answer, question: {question: visible_from, place: "{place}"}}]

# --- taught phrases ----------------------------------------------------------
- say:
    - do {alias}
    - run {alias}
    - start {alias}
    - perform {alias}
    - execute {alias}
    - do your {alias}
    - do the {alias}
    - time for {alias}
    - go do {alias}
    - carry out {alias}
  plan: [{op: run_alias, phrase: "{alias}"}]
