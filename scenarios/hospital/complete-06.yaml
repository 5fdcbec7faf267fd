format: mllm-search.scenario/1
id: hospital-complete-06
title: Dr. Rahman writing clinic letters before her evening ward round
environment: hospital
schedule_type: complete
start_time: "17:10"
time_limit_min: 45
robot_start: {region: recovery_ward}
query: >-
  Find Dr. Aisha Rahman, a doctor in a white coat with a stethoscope and glasses, and get her
  signature on the transfer letter for tomorrow's patient.
target:
  name: Dr. Aisha Rahman
  appearance: {role: doctor, clothing: white coat, accessories: [stethoscope, glasses]}
  itinerary:
    - {region: exam_rooms, from: "13:00", to: "16:58", activity: outpatient clinic, near: bed}
    - {region: doctors_offices, from: "17:02", to: "17:30", activity: writing clinic letters, near: desk}
    - {region: patient_ward, from: "17:34", to: "18:30", activity: evening ward round, near: bed}
user_schedule:
  - "13:00-17:00 outpatient clinic in the Exam Rooms"
  - "17:00-17:30 clinic letters in the Doctors' Offices (west office)"
  - "17:30-18:30 evening ward round in the Patient Ward"
database:
  - "Doctors' Offices west office booked 17:00-17:30 by Dr. Aisha Rahman (clinic letters)."
  - "Doctors' Offices east office: Dr. Ben Carter, on call 16:00-20:00."
  - "Patient Ward: evening round at 17:30 led by Dr. Aisha Rahman; nurse Joan Pike assisting."
  - "Main Lobby: floor polishing after 19:00."
distractors:
  - name: Dr. Ben Carter
    appearance: {role: doctor, clothing: white coat, accessories: [stethoscope]}
    itinerary:
      - {region: doctors_offices, from: "16:00", to: "18:30", activity: on call in the east office, near: chair}
  - name: Nurse Joan Pike
    appearance: {role: nurse, clothing: blue scrubs, accessories: [glasses]}
    itinerary:
      - {region: patient_ward, from: "15:00", to: "19:00", activity: ward nurse, near: medical cart}
  - name: Cleaner Mehmet Aydin
    appearance: {role: cleaner, clothing: grey uniform, accessories: [yellow gloves]}
    itinerary:
      - {region: main_lobby, from: "16:30", to: "18:00", activity: emptying bins, near: chair}
rationale: >-
  The complete schedule and the office booking put Dr. Rahman in the Doctors' Offices from 17:00
  to 17:30; at 17:30 she walks to the Patient Ward for her round, which the schedule and the ward
  entry give as the next place. Dr. Carter in the other office is a look-alike (white coat and
  stethoscope, no glasses).
