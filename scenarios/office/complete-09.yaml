format: mllm-search.scenario/1
id: office-complete-09
title: A sales rep finishes his client calls and heads to team drinks
environment: office
schedule_type: complete
start_time: "17:10"
time_limit_min: 45
robot_start: {region: cubicles_west}
query: >-
  Find Marco Rossi, a sales representative in a light blue shirt with a headset, and hand him the
  signed order form from the courier.
target:
  name: Marco Rossi
  appearance: {role: sales representative, clothing: light blue shirt, accessories: [headset]}
  itinerary:
    - {region: open_cubicles, from: "16:00", to: "17:45", activity: client calls, near: desk}
    - {region: cafeteria, from: "17:49", to: "18:40", activity: team drinks, near: table}
user_schedule:
  - "13:00-16:00 client visits outside the office"
  - "16:00-17:45 client calls at his desk in the Open Cubicles"
  - "17:45-18:30 sales team drinks in the Cafeteria"
database:
  - "Cafeteria reserved 17:45-18:30 for the sales team's end-of-quarter drinks."
  - "Badge log 15:56: Marco Rossi entered through the front entrance."
  - "Hot-desk booking: Marco Rossi, a desk in the Open Cubicles, 16:00-17:45."
  - "North Meeting Rooms booked 17:00-18:00 by Leo Brandt (sales): contract call."
distractors:
  - name: Leo Brandt
    appearance: {role: sales representative, clothing: light blue shirt}
    itinerary:
      - {region: meeting_rooms_north, from: "16:55", to: "18:00", activity: contract call, near: desk}
  - name: Nina Vogel
    appearance: {role: sales representative, clothing: grey blazer, accessories: [headset]}
    itinerary:
      - {region: open_cubicles, from: "16:30", to: "17:40", activity: calls, near: desk}
      - {region: cafeteria, from: "17:44", to: "18:30", activity: team drinks, near: table}
  - name: Ivan Petrov
    appearance: {role: cleaner, clothing: teal uniform, accessories: [mop]}
    itinerary:
      - {region: cubicles_west, from: "17:00", to: "18:00", activity: emptying bins, near: desk}
rationale: >-
  The complete schedule puts Marco at his Open Cubicles desk until 17:45 and then at the sales
  drinks in the Cafeteria next door, so the robot should cross the floor to the Open Cubicles and
  follow him to the Cafeteria if it arrives late. Leo Brandt wears the same shirt without a
  headset; Nina Vogel has a headset but a grey blazer.
