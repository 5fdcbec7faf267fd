format: mllm-search.scenario/1
id: office-partial-05
title: The facilities manager supervises new coffee machines in the cafeteria
environment: office
schedule_type: partial
start_time: "10:35"
time_limit_min: 45
robot_start: {region: executive_office}
query: >-
  Find Irene Walsh, the facilities manager in a dark green fleece with a walkie-talkie, and tell
  her the elevator is making a strange noise.
target:
  name: Irene Walsh
  appearance: {role: facilities manager, clothing: dark green fleece, accessories: [walkie-talkie]}
  itinerary:
    - {region: back_lobby, from: "09:00", to: "09:55", activity: checking deliveries, near: reception desk}
    - {region: cafeteria, from: "10:00", to: "11:30", activity: supervising the coffee machine install, near: coffee machine}
    - {region: back_lobby, from: "11:35", to: "12:30", activity: supplier meeting, near: reception desk}
user_schedule:
  - "08:00-09:00 building walk-round"
  - "09:00-10:00 deliveries at the back entrance in the Back Lobby"
  - "11:30-12:30 meeting with the cleaning supplier in the Back Lobby"
database:
  - "Facilities work order #77: install the new coffee machines in the Cafeteria 10:00-11:30, supervised by Irene Walsh; the vendor needs her sign-off."
  - "Facilities work order #78: replace the Staff Kitchen tap, Friday 14:00 (Irene Walsh)."
  - "Cafeteria: coffee is free from the new machines from 11:30."
  - "Reception Area: the TV shows the company newsletter."
distractors:
  - name: Bruno Silva
    appearance: {role: technician, clothing: dark green fleece}
    itinerary:
      - {region: cafeteria, from: "10:00", to: "11:40", activity: installing the coffee machines, near: kitchen counter}
  - name: Harriet Cole
    appearance: {role: facilities manager, clothing: navy fleece, accessories: [walkie-talkie]}
    itinerary:
      - {region: staff_kitchen, from: "10:00", to: "11:00", activity: checking the tap, near: kitchen counter}
      - {region: cubicles_west, from: "11:05", to: "12:00", activity: walk-round, near: desk}
  - name: Luis Ortega
    appearance: {role: employee, clothing: green polo shirt}
    itinerary:
      - {region: cafeteria, from: "10:20", to: "10:50", activity: coffee break, near: table}
      - {region: open_cubicles, from: "10:54", to: "12:00", activity: desk work, near: desk}
rationale: >-
  The schedule has a gap 10:00-11:30; work order #77 fills it with Irene supervising the coffee
  machine install in the Cafeteria, the farthest region from the robot's start in the
  Executive Office. The Staff Kitchen work order is for Friday at 14:00. Bruno Silva
  wears the same green fleece without a walkie-talkie; Harriet Cole has a walkie-talkie but a
  navy fleece.
