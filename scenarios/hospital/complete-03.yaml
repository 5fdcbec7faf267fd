format: mllm-search.scenario/1
id: hospital-complete-03
title: Returning Mr. Jensen's reading glasses during his ECG in the Exam Rooms
environment: hospital
schedule_type: complete
start_time: "09:20"
time_limit_min: 45
robot_start: {region: doctors_offices}
query: >-
  Find the patient Harold Jensen, an elderly man in a hospital gown with a patient wristband and
  a walking cane, and give him the reading glasses he left at reception.
target:
  name: Harold Jensen
  appearance: {role: patient, clothing: hospital gown, accessories: [wristband, walking cane]}
  itinerary:
    - {region: patient_rooms_west, from: "07:30", to: "08:55", activity: breakfast and rest in bed 2, near: bed}
    - {region: exam_rooms, from: "09:00", to: "09:40", activity: blood pressure check and ECG, near: bed}
    - {region: patient_rooms_west, from: "09:45", to: "11:30", activity: resting in bed 2, near: bed}
user_schedule:
  - "07:30-09:00 breakfast and rest in Patient Rooms (West), bed 2"
  - "09:00-09:40 blood pressure check and ECG in the Exam Rooms"
  - "09:45-11:30 rest in Patient Rooms (West), bed 2"
  - "11:30-12:00 visit from his son"
database:
  - "Exam Rooms booking 09:00-09:40: ECG and blood pressure check, patient Harold Jensen (Patient Rooms (West), bed 2), nurse Ines Duarte."
  - "Main Lobby lost and found 08:50: reading glasses handed in, case labelled 'H. Jensen'."
  - "Patient Rooms (West) bed 3: Mr. Walter Frost, bed rest, no visitors before 11:00."
  - "Elevator 1 inspection 14:00-14:30."
distractors:
  - name: Walter Frost
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband]}
    itinerary:
      - {region: patient_rooms_west, from: "07:00", to: "12:00", activity: bed rest in bed 3, near: bed}
  - name: Nurse Ines Duarte
    appearance: {role: nurse, clothing: blue scrubs, accessories: [stethoscope]}
    itinerary:
      - {region: exam_rooms, from: "08:30", to: "10:30", activity: running the ECG appointments, near: monitor}
  - name: visitor
    appearance: {role: visitor, clothing: beige raincoat, accessories: [umbrella]}
    itinerary:
      - {region: main_lobby, from: "09:00", to: "10:00", activity: waiting, near: chair}
rationale: >-
  The schedule is complete: at 09:20 Mr. Jensen is in his 09:00-09:40 ECG in the Exam Rooms
  (the booking confirms it). At 09:40 he walks back to bed 2 in Patient Rooms (West), which the
  schedule also says, so a late robot finds him there. Walter Frost is a look-alike patient
  without a cane.
