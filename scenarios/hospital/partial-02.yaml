format: mllm-search.scenario/1
id: hospital-partial-02
title: The physiotherapist mobilising hip patients in Patient Rooms (West) (incomplete schedule)
environment: hospital
schedule_type: partial
start_time: "13:00"
time_limit_min: 45
robot_start: {region: elevator_lobby}
query: >-
  Find the physiotherapist Noor Aziz, a woman in a navy polo shirt with an ID badge and a
  resistance band, and give her the new walking frame order.
target:
  name: Noor Aziz
  appearance: {role: physiotherapist, clothing: navy polo shirt, accessories: [ID badge, resistance band]}
  itinerary:
    - {region: exam_rooms, from: "08:00", to: "10:30", activity: physiotherapy sessions, near: bed}
    - {region: doctors_offices, from: "10:35", to: "11:25", activity: writing notes, near: chair}
    - {region: staff_lounge, from: "11:32", to: "12:15", activity: lunch, near: armchair}
    - {region: patient_rooms_west, from: "12:25", to: "13:55", activity: mobilising two hip replacement patients, near: bed}
    - {region: doctors_offices, from: "14:00", to: "16:00", activity: team meeting, near: chair}
user_schedule:
  - "08:00-10:30 outpatient physiotherapy sessions in the Exam Rooms"
  - "14:00-16:00 rehabilitation team meeting in the Doctors' Offices"
database:
  - "Physiotherapy referrals today: mobilisation of two patients after hip replacement in Patient Rooms (West), beds 2 and 3, after lunch and before 14:00, physiotherapist Noor Aziz."
  - "Staff Lounge card access: Noor Aziz 11:32."
  - "Patient Ward: no physiotherapy referrals today."
  - "Physiotherapist Ben Ahmadi: outpatient sessions in the Exam Rooms 12:00-16:00."
  - "Main Lobby: hand sanitiser dispensers refilled."
distractors:
  - name: Ben Ahmadi
    appearance: {role: physiotherapist, clothing: navy polo shirt, accessories: [ID badge]}
    itinerary:
      - {region: exam_rooms, from: "12:00", to: "16:00", activity: outpatient sessions, near: bed}
  - name: Mr. Bruno Keller
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband, walking frame]}
    itinerary:
      - {region: patient_rooms_west, from: "08:00", to: "16:00", activity: hip replacement patient in bed 2, near: bed}
  - name: Nurse Helen Ward
    appearance: {role: nurse, clothing: blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: patient_rooms_west, from: "12:00", to: "16:00", activity: ward nurse, near: medical cart}
rationale: >-
  Incomplete schedule: nothing is known between 10:30 and 14:00 (3.5 h). The referral list says
  Noor Aziz mobilises two hip patients in Patient Rooms (West) after lunch and before 14:00, and
  the lounge card access at 11:32 shows lunch is behind her at 13:00. Ben Ahmadi is a look-alike
  physiotherapist (no resistance band) in the Exam Rooms, near the robot's start.
