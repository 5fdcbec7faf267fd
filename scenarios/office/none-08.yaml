format: mllm-search.scenario/1
id: office-none-08
title: A visiting client has lunch with the sales director
environment: office
schedule_type: none
start_time: "12:45"
time_limit_min: 45
robot_start: {region: cubicles_west}
query: >-
  Find the client Yuki Sato, a woman in a cream coat with a red handbag who is visiting the sales
  director, and return the umbrella she left at the front desk.
target:
  name: Yuki Sato
  appearance: {role: client, clothing: cream coat, accessories: [red handbag]}
  itinerary:
    - {region: reception_area, from: "12:10", to: "12:17", activity: signing in, near: reception desk}
    - {region: cafeteria, from: "12:22", to: "13:40", activity: lunch with Julia Novak, near: table}
    - {region: reception_area, from: "13:45", to: "13:55", activity: signing out, near: reception desk}
database:
  - "Visitor log 12:10: Yuki Sato (Sato Trading) signed in; host Julia Novak (sales director); umbrella left at the desk."
  - "Cafeteria: table 3 reserved 12:15-13:30 for Julia Novak and guest."
  - "Julia Novak's shared calendar: 12:15-13:30 lunch with a client; 13:30-14:00 contract signing in the Private Offices."
  - "Staff Kitchen: closed 12:00-14:00 for cleaning."
distractors:
  - name: Julia Novak
    appearance: {role: director, clothing: cobalt blue dress, accessories: [gold earrings]}
    itinerary:
      - {region: cafeteria, from: "12:20", to: "13:40", activity: client lunch, near: table}
  - name: Clara Jung
    appearance: {role: client, clothing: cream coat, accessories: [black handbag]}
    itinerary:
      - {region: reception_area, from: "12:30", to: "13:20", activity: waiting for her host from sales, near: sofa}
  - name: Amy Chen
    appearance: {role: employee, clothing: red sweater, accessories: [tablet]}
    itinerary:
      - {region: cafeteria, from: "12:30", to: "13:15", activity: lunch, near: table}
  - name: Rosa Delgado
    appearance: {role: cleaner, clothing: teal uniform, accessories: [rubber gloves, cleaning cart]}
    itinerary:
      - {region: staff_kitchen, from: "12:00", to: "14:00", activity: cleaning, near: kitchen counter}
rationale: >-
  Visitors have no schedule, but Yuki signed in at 12:10 for Julia Novak, whose shared calendar
  and the Cafeteria reservation put them at lunch 12:15-13:30 (it runs a little long), so the
  Cafeteria is the most likely place; the Reception Area (where visitors wait) and the Private
  Offices (the later signing) are the fallbacks. Clara Jung, another client waiting in the
  Reception Area, wears the same cream coat but a black handbag.
