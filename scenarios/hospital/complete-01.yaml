format: mllm-search.scenario/1
id: hospital-complete-01
title: Insulin pens for Nurse Shah on her morning medication round in the Patient Ward
environment: hospital
schedule_type: complete
start_time: "08:15"
time_limit_min: 45
robot_start: {region: main_lobby}
query: >-
  Find Nurse Priya Shah, a nurse in blue scrubs with a face mask and a red lanyard, and bring her
  the replacement insulin pens from the pharmacy for her medication round.
target:
  name: Nurse Priya Shah
  appearance: {role: nurse, clothing: blue scrubs, accessories: [face mask, red lanyard]}
  itinerary:
    - {region: main_lobby, from: "07:00", to: "07:57", activity: shift handover at the nurses' station, near: reception desk}
    - {region: patient_ward, from: "08:01", to: "09:30", activity: morning medication round, near: medical cart}
    - {region: staff_lounge, from: "09:34", to: "10:00", activity: break, near: sofa}
user_schedule:
  - "07:00-08:00 shift handover at the nurses' station in the Main Lobby"
  - "08:00-09:30 morning medication round in the Patient Ward (beds 1-3)"
  - "09:30-10:00 break in the Staff Lounge"
  - "10:00-13:00 admissions at the nurses' station in the Main Lobby"
database:
  - "Pharmacy 07:50: replacement insulin pens for the Patient Ward are ready; Nurse Priya Shah asked for them before the end of her 08:00-09:30 round."
  - "Patient Rooms (West) morning medication round 08:00-09:00: Nurse Tom Becker."
  - "Staff Lounge: coffee machine out of order until further notice."
  - "Patient Ward bed 3: patient at risk of falls, bed alarm on."
distractors:
  - name: Nurse Tom Becker
    appearance: {role: nurse, clothing: blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: patient_rooms_west, from: "08:00", to: "09:00", activity: medication round, near: medical cart}
  - name: Mr. Arthur Bell
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband]}
    itinerary:
      - {region: patient_ward, from: "06:00", to: "12:00", activity: resting in bed 3, near: bed}
  - name: Receptionist Dana Quinn
    appearance: {role: receptionist, clothing: grey cardigan, accessories: [headset]}
    itinerary:
      - {region: main_lobby, from: "07:00", to: "12:00", activity: front desk, near: reception desk}
rationale: >-
  The schedule is complete and true: at 08:15 Nurse Shah is on her 08:00-09:30 medication round
  in the Patient Ward, which the pharmacy note confirms. Tom Becker wears the same scrubs and
  mask but no red lanyard and works in Patient Rooms (West).
