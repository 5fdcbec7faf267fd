format: mllm-search.scenario/1
id: hospital-shifted-01
title: A code blue in the ICU keeps Dr. Rivera past her clinic start
environment: hospital
schedule_type: shifted
start_time: "10:10"
time_limit_min: 45
robot_start: {region: main_lobby}
query: >-
  Find Dr. Maya Rivera, a doctor in a white coat with a stethoscope, and hand her the lab
  results for bed 2.
target:
  name: Dr. Maya Rivera
  appearance: {role: doctor, clothing: white coat, accessories: [stethoscope]}
  itinerary:
    - {region: patient_ward, from: "08:30", to: "09:52", activity: ward round, near: bed}
    - {region: icu, from: "09:55", to: "11:20", activity: stabilising the patient in bed 2 after the code blue, near: bed}
    - {region: exam_rooms, from: "11:25", to: "12:30", activity: outpatient clinic}
user_schedule:
  - "08:30-10:00 ward round in the Patient Ward"
  - "10:00-12:00 outpatient clinic in the Exam Rooms"
database:
  - "09:54 code blue called in the ICU, bed 2; Dr. Maya Rivera responded and is leading the resuscitation team."
  - "ICU staffing note: the code blue team stays with the patient until they are stable, usually 60-90 minutes."
  - "Exam Rooms reception: Dr. Rivera's 10:00 and 10:30 clinic appointments are postponed to 11:30."
  - "Cafeteria menu today: vegetable soup."
distractors:
  - name: Dr. Omar Haddad
    appearance: {role: doctor, clothing: white coat, accessories: [glasses]}
    itinerary:
      - {region: exam_rooms, from: "09:00", to: "12:00", activity: clinic}
  - name: Nurse Lea Park
    appearance: {role: nurse, clothing: blue scrubs}
    itinerary:
      - {region: icu, from: "08:00", to: "12:00", activity: monitoring, near: monitor}
  - name: visitor
    appearance: {role: visitor, clothing: green jacket}
    itinerary:
      - {region: main_lobby, from: "09:30", to: "10:40", activity: waiting, near: chair}
      - {region: patient_ward, from: "10:45", to: "11:30", activity: visiting}
rationale: >-
  The schedule says clinic from 10:00, but the 09:54 code blue and the postponed appointments
  place her in the ICU with the bed-2 patient until about 11:20.
