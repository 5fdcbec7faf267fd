format: mllm-search.scenario/1
id: hospital-shifted-08
title: Mr. Farouk's appendectomy moved forward after a cancellation
environment: hospital
schedule_type: shifted
start_time: "13:30"
time_limit_min: 45
robot_start: {region: patient_rooms_west}
query: >-
  Find the patient Ahmed Farouk, a man in a surgical gown with a wristband and a blue hair cap,
  and deliver the blood bank's cross-match confirmation to him and his care team.
target:
  name: Ahmed Farouk
  appearance: {role: patient, clothing: surgical gown, accessories: [wristband, blue hair cap]}
  itinerary:
    - {region: patient_rooms_west, from: "08:00", to: "13:05", activity: fasting before surgery in bed 3, near: bed}
    - {region: operating_room, from: "13:12", to: "14:30", activity: appendectomy, near: stretcher}
    - {region: recovery_ward, from: "14:40", to: "17:00", activity: recovery, near: curtain}
user_schedule:
  - "08:00-14:30 fasting and rest in Patient Rooms (West), bed 3"
  - "14:30-15:00 pre-operative preparation"
  - "15:00-16:15 appendectomy in the Operating Room"
  - "16:15-18:00 Recovery Ward"
database:
  - "Operating Room 12:55: the 13:00 case was cancelled; Ahmed Farouk's appendectomy moved forward to 13:15; porter collected him from Patient Rooms (West) at 13:05."
  - "Blood bank: cross-match for Ahmed Farouk completed 13:20."
  - "Patient Rooms (West) bed 1: Mr. Walter Frost, fasting for a 16:00 scan."
  - "Main Lobby: flower deliveries are not allowed in the Recovery Ward."
distractors:
  - name: Walter Frost
    appearance: {role: patient, clothing: surgical gown, accessories: [wristband]}
    itinerary:
      - {region: patient_rooms_west, from: "08:00", to: "15:30", activity: fasting in bed 1, near: bed}
  - name: Dr. Kenji Watanabe
    appearance: {role: surgeon, clothing: green scrubs, accessories: [surgical cap, face mask]}
    itinerary:
      - {region: operating_room, from: "13:00", to: "14:35", activity: appendectomy, near: anesthesia machine}
  - name: Nurse Helen Ward
    appearance: {role: nurse, clothing: blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: patient_rooms_west, from: "12:00", to: "16:00", activity: ward nurse, near: medical cart}
rationale: >-
  The schedule has Mr. Farouk resting in Patient Rooms (West) until 14:30, but the 12:55 entry
  moved his appendectomy forward to 13:15 and says the porter took him at 13:05: at 13:30 he is
  on the stretcher in the Operating Room. Walter Frost in Patient Rooms (West), where the robot
  starts, is a look-alike patient without the hair cap.
