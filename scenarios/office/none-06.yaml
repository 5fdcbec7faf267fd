format: mllm-search.scenario/1
id: office-none-06
title: The afternoon cleaner is on her desk round in the west cubicles
environment: office
schedule_type: none
start_time: "14:00"
time_limit_min: 45
robot_start: {region: conference_room}
query: >-
  Coffee was spilled on the Conference Room carpet. Find Marta Kowalska, the afternoon cleaner in
  a purple tunic with rubber gloves and a mop, and ask her to come and clean it.
target:
  name: Marta Kowalska
  appearance: {role: cleaner, clothing: purple tunic, accessories: [rubber gloves, mop]}
  itinerary:
    - {region: cubicles_west, from: "13:30", to: "15:00", activity: wiping desks and emptying bins, near: desk}
    - {region: cubicles_east, from: "15:04", to: "16:00", activity: wiping desks and emptying bins, near: desk}
database:
  - "Cleaning rota, afternoon shift (Marta Kowalska): 13:30-15:00 West Cubicles desks and bins, 15:00-16:00 East Cubicles, 16:00-17:00 Staff Kitchen."
  - "Cleaning rota note: the Cafeteria after-lunch clean is done by the catering staff this week."
  - "Facilities 13:50: Marta Kowalska reported a broken bin lid in the West Cubicles."
  - "Conference Room booked 14:30-15:30 by Sofia Lindqvist: agency pitch."
distractors:
  - name: Ivan Petrov
    appearance: {role: cleaner, clothing: purple tunic, accessories: [rubber gloves]}
    itinerary:
      - {region: cafeteria, from: "13:30", to: "15:00", activity: restocking napkins, near: kitchen counter}
  - name: Maria Lopez
    appearance: {role: caterer, clothing: white chef jacket, accessories: [apron]}
    itinerary:
      - {region: cafeteria, from: "13:30", to: "15:00", activity: after-lunch clean, near: dishwasher}
  - name: Sara Quinn
    appearance: {role: employee, clothing: beige cardigan}
    itinerary:
      - {region: cubicles_west, from: "13:00", to: "17:00", activity: desk work, near: desk}
rationale: >-
  The cleaner has no schedule in the system, but the cleaning rota puts her afternoon shift in the
  West Cubicles 13:30-15:00 and she reported a bin there at 13:50, so the West Cubicles are the
  most likely place; the East Cubicles (her next stop) and the Staff Kitchen next door are the
  fallbacks. The robot starts far away in the Conference Room. Ivan Petrov in the Cafeteria
  wears the same purple tunic and gloves but has no mop.
