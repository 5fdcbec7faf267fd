format: mllm-search.scenario/1
id: office-shifted-02
title: The staff kitchen is closed for renovation, so lunch moves to the cafeteria
environment: office
schedule_type: shifted
start_time: "12:15"
time_limit_min: 45
robot_start: {region: cubicles_west}
query: >-
  Find Kenji Watanabe, an engineer in an olive jacket with glasses and a lunch bag, and give him
  the house keys his partner left at the front desk.
target:
  name: Kenji Watanabe
  appearance: {role: engineer, clothing: olive jacket, accessories: [glasses, lunch bag]}
  itinerary:
    - {region: cubicles_west, from: "09:00", to: "11:58", activity: desk work, near: desk}
    - {region: cafeteria, from: "12:05", to: "13:00", activity: lunch, near: table}
    - {region: cubicles_west, from: "13:06", to: "17:00", activity: desk work, near: desk}
user_schedule:
  - "09:00-12:00 desk work in the West Cubicles"
  - "12:00-13:00 lunch in the Staff Kitchen"
  - "13:00-17:00 desk work in the West Cubicles"
database:
  - "Facilities: the Staff Kitchen is closed today 11:00-15:00 for renovation (new counters); staff please use the Cafeteria for lunch."
  - "Cafeteria: the microwaves by the counter are available to staff bringing their own lunch."
  - "Facilities: the renovation crew is working in the Staff Kitchen until 15:00."
  - "Central Meeting Rooms booked 12:00-13:00 by Carla Diaz: lunch and learn (cancelled)."
distractors:
  - name: Noah Williams
    appearance: {role: engineer, clothing: olive jacket, accessories: [lunch bag]}
    itinerary:
      - {region: cafeteria, from: "12:00", to: "12:50", activity: lunch, near: microwave}
      - {region: cubicles_east, from: "12:55", to: "15:00", activity: desk work, near: desk}
  - name: Bruno Silva
    appearance: {role: construction worker, clothing: orange hi-vis vest, accessories: [hard hat]}
    itinerary:
      - {region: staff_kitchen, from: "11:00", to: "15:00", activity: fitting new counters, near: kitchen counter}
  - name: Tom Reyes
    appearance: {role: engineer, clothing: grey sweater, accessories: [glasses]}
    itinerary:
      - {region: cubicles_west, from: "09:00", to: "17:00", activity: desk work, near: desk}
rationale: >-
  His schedule says lunch in the Staff Kitchen at 12:00, but the kitchen is closed for renovation
  and staff are sent to the Cafeteria, so at 12:15 Kenji eats there until 13:00. The robot starts
  next to the kitchen, which holds only the renovation crew. Noah Williams in the Cafeteria wears
  the same olive jacket and lunch bag but no glasses.
