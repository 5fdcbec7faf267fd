format: mllm-search.scenario/1
id: office-complete-03
title: A marketing manager leaves the campaign review for lunch
environment: office
schedule_type: complete
start_time: "11:50"
time_limit_min: 45
robot_start: {region: staff_kitchen}
query: >-
  Find Sofia Lindqvist, the marketing manager in a red blazer carrying a tablet, and give her the
  printed campaign mock-ups from the print shop.
target:
  name: Sofia Lindqvist
  appearance: {role: manager, clothing: red blazer, accessories: [tablet]}
  itinerary:
    - {region: conference_room, from: "10:30", to: "12:00", activity: campaign review, near: whiteboard}
    - {region: cafeteria, from: "12:04", to: "13:00", activity: lunch, near: table}
    - {region: open_cubicles, from: "13:04", to: "17:00", activity: desk work, near: desk}
user_schedule:
  - "09:00-10:30 email and planning at her desk in the Open Cubicles"
  - "10:30-12:00 campaign review in the Conference Room"
  - "12:00-13:00 lunch in the Cafeteria"
  - "13:00-17:00 desk work in the Open Cubicles"
database:
  - "Conference Room booked 10:30-12:00 by Sofia Lindqvist: spring campaign review."
  - "Cafeteria lunch service 11:45-14:00; today's special is ramen."
  - "Staff Kitchen: the left coffee machine is out of order, a technician comes tomorrow."
distractors:
  - name: Hanna Berg
    appearance: {role: manager, clothing: red blazer}
    itinerary:
      - {region: conference_room, from: "10:30", to: "12:00", activity: campaign review, near: chair}
      - {region: open_cubicles, from: "12:04", to: "14:00", activity: desk work, near: desk}
  - name: Luis Ortega
    appearance: {role: employee, clothing: green polo shirt}
    itinerary:
      - {region: cafeteria, from: "11:40", to: "12:40", activity: lunch, near: table}
  - name: Amy Chen
    appearance: {role: employee, clothing: red sweater, accessories: [tablet]}
    itinerary:
      - {region: staff_kitchen, from: "11:30", to: "12:30", activity: lunch, near: table}
rationale: >-
  The complete schedule puts Sofia in the Conference Room until 12:00 and then at lunch in the
  Cafeteria, so the robot should head east: the Conference Room first, then the Cafeteria,
  where she eats 12:04-13:00. Hanna Berg wears the same red blazer without a tablet and goes to
  the Open Cubicles; Amy Chen has a tablet but a red sweater.
