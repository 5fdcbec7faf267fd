format: mllm-search.scenario/1
id: hospital-none-07
title: The on-call doctor with a broken pager on his lunch break
environment: hospital
schedule_type: none
start_time: "12:50"
time_limit_min: 45
robot_start: {region: icu}
query: >-
  Find Dr. Javier Morales, the on-call doctor in a white coat with a stethoscope and red
  glasses; his pager is broken and he is on his lunch break. Tell him the ICU needs him for a review.
target:
  name: Dr. Javier Morales
  appearance: {role: doctor, clothing: white coat, accessories: [stethoscope, red glasses]}
  itinerary:
    - {region: exam_rooms, from: "09:00", to: "12:20", activity: clinic, near: bed}
    - {region: staff_lounge, from: "12:28", to: "13:40", activity: lunch, near: sofa}
    - {region: icu, from: "13:47", to: "15:00", activity: ICU review, near: bed}
database:
  - "Cafeteria closed today (renovation); a sandwich lunch for staff was delivered to the Staff Lounge at 12:30."
  - "On-call rota: Dr. Javier Morales 08:00-20:00; his morning clinic in the Exam Rooms ended 12:20."
  - "IT: pagers of the medical team being replaced; some are out of order today."
  - "Doctors' Offices west office: Dr. Ben Carter, 12:00-14:00."
distractors:
  - name: Dr. Ben Carter
    appearance: {role: doctor, clothing: white coat, accessories: [stethoscope]}
    itinerary:
      - {region: doctors_offices, from: "12:00", to: "14:00", activity: paperwork, near: desk}
  - name: Dr. Omar Haddad
    appearance: {role: doctor, clothing: white coat, accessories: [stethoscope, glasses]}
    itinerary:
      - {region: staff_lounge, from: "12:35", to: "13:15", activity: lunch, near: armchair}
      - {region: exam_rooms, from: "13:20", to: "15:00", activity: afternoon clinic, near: bed}
  - name: Nurse Beatriz Costa
    appearance: {role: nurse, clothing: blue scrubs, accessories: [black cap]}
    itinerary:
      - {region: staff_lounge, from: "12:40", to: "13:20", activity: lunch, near: table}
rationale: >-
  No schedule. He is on his lunch break, the cafeteria is closed and staff lunch was delivered to
  the Staff Lounge, so the lounge is the most likely place; the Doctors' Offices and the Main
  Lobby vending machines are the other candidates. Dr. Haddad in the lounge is a look-alike
  doctor with ordinary glasses. The robot starts far away in the ICU.
