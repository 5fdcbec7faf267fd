format: mllm-search.scenario/1
id: hospital-partial-07
title: The dietitian's lunch with the canteen closed
environment: hospital
schedule_type: partial
start_time: "12:30"
time_limit_min: 45
robot_start: {region: main_lobby}
query: >-
  Find the dietitian Laura Fischer, a woman in a teal polo shirt with glasses and a clipboard,
  and give her the meal plan request for the new diabetic patient; she is probably on her lunch
  break and had brought a lunch box to warm up.
target:
  name: Laura Fischer
  appearance: {role: dietitian, clothing: teal polo shirt, accessories: [glasses, clipboard]}
  itinerary:
    - {region: patient_rooms_east, from: "09:00", to: "11:30", activity: nutrition assessments, near: bed}
    - {region: doctors_offices, from: "11:35", to: "12:15", activity: writing notes, near: desk}
    - {region: staff_lounge, from: "12:20", to: "13:20", activity: lunch, near: kitchen counter}
    - {region: main_lobby, from: "13:25", to: "15:00", activity: diabetes education class, near: chair}
user_schedule:
  - "09:00-11:30 nutrition assessments in Patient Rooms (East)"
  - "13:30-15:00 diabetes education class in the Main Lobby seating area"
database:
  - "Canteen closed today for renovation; staff are asked to use the Staff Lounge kitchen and refrigerator for lunch."
  - "Staff Lounge reopened at 12:00 after cleaning."
  - "Dietitian Maria Evans: ward meal audit in the Patient Ward 12:00-14:00."
  - "Main Lobby: the west vending machine is out of order."
distractors:
  - name: Maria Evans
    appearance: {role: dietitian, clothing: teal polo shirt, accessories: [clipboard]}
    itinerary:
      - {region: patient_ward, from: "12:00", to: "14:00", activity: meal audit, near: table}
  - name: Nurse Kofi Boateng
    appearance: {role: nurse, clothing: dark blue scrubs, accessories: [glasses]}
    itinerary:
      - {region: staff_lounge, from: "12:30", to: "13:10", activity: lunch, near: sofa}
  - name: Dr. Robert Hale
    appearance: {role: doctor, clothing: white coat, accessories: [glasses, stethoscope]}
    itinerary:
      - {region: main_lobby, from: "12:30", to: "13:15", activity: buying a snack, near: vending machine}
rationale: >-
  The schedule has a 2 h gap (11:30-13:30). The query says lunch with a lunch box to warm up,
  and the canteen is closed, so staff eat in the Staff Lounge kitchen: she is there from 12:20
  to 13:20. Maria Evans is a look-alike dietitian without glasses in the Patient Ward, next to
  the lounge.
