format: mllm-search.scenario/1
id: office-shifted-07
title: The first aider is called to a colleague who fainted at his desk
environment: office
schedule_type: shifted
start_time: "11:20"
time_limit_min: 45
robot_start: {region: staff_kitchen}
query: >-
  Find Nadia Petrova, the HR officer and first aider in a white cardigan with a red first-aid bag,
  and bring her the blood pressure monitor from the first-aid cabinet.
target:
  name: Nadia Petrova
  appearance: {role: employee, clothing: white cardigan, accessories: [first-aid bag]}
  itinerary:
    - {region: meeting_rooms_south, from: "10:00", to: "11:05", activity: training session}
    - {region: cubicles_east, from: "11:09", to: "12:15", activity: first aid for a colleague, near: desk}
    - {region: cubicles_west, from: "12:20", to: "13:00", activity: desk work, near: desk}
user_schedule:
  - "09:00-10:00 desk work in the West Cubicles"
  - "10:00-11:00 benefits training in the South Meeting Rooms"
  - "11:00-12:00 payroll queries at her desk in the West Cubicles"
  - "12:00-13:00 lunch"
database:
  - "11:08 First-aid call: Kofi Mensah fainted at his desk in the East Cubicles (desk E-3); first aider Nadia Petrova responded and is with him."
  - "11:12 Paramedics called for Kofi Mensah, estimated arrival 11:45; the first aider stays with the patient until they hand over."
  - "South Meeting Rooms: benefits training 10:00-11:00 ended on time."
  - "West Cubicles: the window blinds will be replaced next week."
distractors:
  - name: Kofi Mensah
    appearance: {role: employee, clothing: orange t-shirt}
    itinerary:
      - {region: cubicles_east, from: "10:00", to: "12:10", activity: recovering, near: desk}
      - {region: reception_area, from: "12:14", to: "12:30", activity: leaving with the paramedics, near: sofa}
  - name: Ella Novak
    appearance: {role: employee, clothing: white cardigan}
    itinerary:
      - {region: cubicles_west, from: "10:30", to: "13:00", activity: payroll work, near: desk}
  - name: Paramedic Jon Berg
    appearance: {role: paramedic, clothing: green uniform, accessories: [medical bag]}
    itinerary:
      - {region: reception_area, from: "11:15", to: "11:43", activity: waiting to be let in, near: reception desk}
      - {region: cubicles_east, from: "11:47", to: "12:10", activity: treating the patient, near: desk}
rationale: >-
  Her schedule puts Nadia at her West Cubicles desk from 11:00, but at 11:08 she answered the
  first-aid call for Kofi Mensah in the East Cubicles and stays until the paramedics take over
  (they arrive about 11:45 and leave after 12:10), so she is in the East Cubicles for the whole
  search. Ella Novak at the West Cubicles wears the same white cardigan without the first-aid bag.
