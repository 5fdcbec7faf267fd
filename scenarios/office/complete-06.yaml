format: mllm-search.scenario/1
id: office-complete-06
title: The afternoon cleaner deep-cleans the staff kitchen
environment: office
schedule_type: complete
start_time: "16:10"
time_limit_min: 45
robot_start: {region: open_cubicles}
query: >-
  Find Rosa Delgado, the cleaner in a teal uniform with rubber gloves and a cleaning cart; coffee
  was spilled in the Back Lobby and she should know.
target:
  name: Rosa Delgado
  appearance: {role: cleaner, clothing: teal uniform, accessories: [rubber gloves, cleaning cart]}
  itinerary:
    - {region: cafeteria, from: "15:00", to: "15:57", activity: cleaning the tables, near: table}
    - {region: staff_kitchen, from: "16:02", to: "17:00", activity: deep clean, near: dishwasher}
    - {region: restrooms, from: "17:04", to: "18:00", activity: cleaning the restrooms, near: toilet}
user_schedule:
  - "14:00-15:00 emptying bins in the Open Cubicles and East Cubicles"
  - "15:00-16:00 cleaning the Cafeteria"
  - "16:00-17:00 deep clean of the Staff Kitchen"
  - "17:00-18:00 cleaning the Restrooms"
database:
  - "Facilities: Staff Kitchen deep clean today 16:00-17:00 (Rosa Delgado); please do not leave dishes in the sink."
  - "Facilities: Cafeteria cleaned at 15:55, signed off by Rosa Delgado."
  - "Open Cubicles: fire extinguisher inspection passed 10:00."
distractors:
  - name: Ivan Petrov
    appearance: {role: cleaner, clothing: teal uniform, accessories: [mop]}
    itinerary:
      - {region: cafeteria, from: "15:30", to: "16:40", activity: mopping, near: kitchen counter}
      - {region: reception_area, from: "16:45", to: "17:30", activity: mopping, near: sofa}
  - name: Ella Novak
    appearance: {role: employee, clothing: yellow dress}
    itinerary:
      - {region: staff_kitchen, from: "16:00", to: "16:20", activity: making tea, near: microwave}
      - {region: cubicles_west, from: "16:23", to: "18:00", activity: desk work, near: desk}
  - name: Mark Stein
    appearance: {role: manager, clothing: blue shirt}
    itinerary:
      - {region: cubicles_west, from: "15:00", to: "17:30", activity: desk work, near: desk}
rationale: >-
  The complete schedule and the facilities notice put Rosa in the Staff Kitchen 16:00-17:00,
  past the end of the search. Ivan Petrov, the other cleaner, wears the same teal uniform but
  carries a mop and is still in the Cafeteria.
