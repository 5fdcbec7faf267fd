format: mllm-search.scenario/1
id: hospital-complete-09
title: Dressing supplies for Nurse Schultz in Patient Rooms (East)
environment: hospital
schedule_type: complete
start_time: "10:40"
time_limit_min: 45
robot_start: {region: patient_ward}
query: >-
  Find Nurse Hannah Schultz, a nurse in purple scrubs with a wristwatch and a face mask, and
  bring her the sterile dressing packs she ordered.
target:
  name: Nurse Hannah Schultz
  appearance: {role: nurse, clothing: purple scrubs, accessories: [wristwatch, face mask]}
  itinerary:
    - {region: main_lobby, from: "08:00", to: "09:55", activity: admissions at the nurses' station, near: reception desk}
    - {region: patient_rooms_east, from: "10:00", to: "11:30", activity: dressing changes, near: bed}
    - {region: staff_lounge, from: "11:35", to: "12:00", activity: break, near: armchair}
user_schedule:
  - "08:00-10:00 admissions at the nurses' station in the Main Lobby"
  - "10:00-11:30 wound dressing changes in Patient Rooms (East)"
  - "11:30-12:00 break in the Staff Lounge"
database:
  - "Stores 10:15: order of sterile dressing packs for Patient Rooms (East), requested by Nurse Hannah Schultz."
  - "Patient Ward: dressing changes this morning done by Nurse Omar Said."
  - "Fire alarm test at 14:00; no evacuation needed."
distractors:
  - name: Nurse Omar Said
    appearance: {role: nurse, clothing: purple scrubs, accessories: [wristwatch]}
    itinerary:
      - {region: patient_ward, from: "09:00", to: "12:00", activity: dressing changes, near: bed}
  - name: Mrs. Elsa Berg
    appearance: {role: patient, clothing: hospital gown, accessories: [bandaged leg]}
    itinerary:
      - {region: patient_rooms_east, from: "08:00", to: "13:00", activity: resting, near: bed}
  - name: Dr. Peter Lowe
    appearance: {role: doctor, clothing: white coat, accessories: [stethoscope]}
    itinerary:
      - {region: patient_rooms_west, from: "10:00", to: "11:15", activity: ward round, near: bed}
rationale: >-
  The complete schedule and the stores order place Nurse Schultz in Patient Rooms (East) for the
  10:00-11:30 dressing changes. Nurse Omar Said, in the Patient Ward where the robot starts, wears
  the same purple scrubs and watch but no mask.
