format: mllm-search.scenario/1
id: hospital-partial-04
title: Walking exercise after knee surgery during a three-hour schedule gap (incomplete schedule)
environment: hospital
schedule_type: partial
start_time: "10:20"
time_limit_min: 45
robot_start: {region: patient_rooms_east}
query: >-
  Find the patient Zoe Mitchell, a young woman in a hospital gown with a wristband and a knee
  brace, and give her the crutches that were just delivered.
target:
  name: Zoe Mitchell
  appearance: {role: patient, clothing: hospital gown, accessories: [wristband, knee brace]}
  itinerary:
    - {region: patient_rooms_west, from: "07:00", to: "09:52", activity: breakfast and dressing change in bed 1, near: bed}
    - {region: exam_rooms, from: "09:58", to: "10:45", activity: physiotherapy walking exercise, near: bed}
    - {region: patient_rooms_west, from: "10:52", to: "12:00", activity: resting in bed 1, near: bed}
user_schedule:
  - "07:00-08:30 breakfast in Patient Rooms (West), bed 1"
  - "11:30-12:00 lunch in bed"
database:
  - "EHR Zoe Mitchell: day 2 after knee arthroscopy; dressing change at the bedside 09:00; physiotherapy walking exercise 10:00-10:45 in the west exam room (Exam Rooms)."
  - "Wheelchair booking 09:50: Zoe Mitchell from Patient Rooms (West) to the Exam Rooms, return after the session."
  - "Patient Rooms (West) bed 2: Mrs. Rita Gomez, day 1 after knee surgery, bed rest."
  - "Pharmacy: discharge medication ready after 15:00."
distractors:
  - name: Rita Gomez
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband]}
    itinerary:
      - {region: patient_rooms_west, from: "07:00", to: "13:00", activity: bed rest in bed 2, near: bed}
  - name: Noor Aziz
    appearance: {role: physiotherapist, clothing: navy polo shirt, accessories: [ID badge, resistance band]}
    itinerary:
      - {region: exam_rooms, from: "08:00", to: "10:50", activity: physiotherapy sessions, near: bed}
  - name: Mr. Dev Sharma
    appearance: {role: patient, clothing: hospital gown, accessories: [knee brace]}
    itinerary:
      - {region: main_lobby, from: "09:30", to: "11:00", activity: day patient waiting for a knee check-up, near: chair}
rationale: >-
  Incomplete schedule: nothing is known from 08:30 to 11:30 (3 h). The EHR and the wheelchair
  booking place her at the 10:00-10:45 walking exercise in the Exam Rooms; afterwards she is
  wheeled back to bed 1 in Patient Rooms (West). Rita Gomez in Patient Rooms (West) is a
  look-alike patient without a knee brace.
