format: mllm-search.scenario/1
id: hospital-complete-04
title: A signed dosage form for the pharmacist reconciling medication in the ICU
environment: hospital
schedule_type: complete
start_time: "11:05"
time_limit_min: 45
robot_start: {region: staff_lounge}
query: >-
  Find the pharmacist Elena Novak, in a white lab coat with glasses and a tablet, and give her
  the signed dosage form for the ICU patient in bed 1.
target:
  name: Elena Novak
  appearance: {role: pharmacist, clothing: white lab coat, accessories: [glasses, tablet]}
  itinerary:
    - {region: main_lobby, from: "08:30", to: "09:55", activity: answering medication queries at the nurses' station, near: reception desk}
    - {region: icu, from: "10:00", to: "12:00", activity: medication reconciliation, near: monitor}
    - {region: staff_lounge, from: "12:05", to: "12:35", activity: lunch, near: kitchen counter}
user_schedule:
  - "08:30-10:00 medication queries at the nurses' station in the Main Lobby"
  - "10:00-12:00 medication reconciliation round in the ICU (beds 1-3)"
  - "12:00-12:30 lunch in the Staff Lounge"
  - "12:30-16:00 pharmacy (ground floor)"
database:
  - "ICU 10:00-12:00: weekly medication reconciliation with pharmacist Elena Novak and the ICU charge nurse."
  - "Patient Ward pharmacy round 10:30-11:30: pharmacist Sam Cole."
  - "ICU bed 1: dosage change for the heparin infusion needs the pharmacist's countersignature."
  - "Cafeteria menu today: lentil curry."
distractors:
  - name: Sam Cole
    appearance: {role: pharmacist, clothing: white lab coat, accessories: [glasses]}
    itinerary:
      - {region: patient_ward, from: "10:30", to: "11:35", activity: pharmacy round, near: medical cart}
      - {region: main_lobby, from: "11:40", to: "12:30", activity: nurses' station, near: reception desk}
  - name: Nurse Grace Lin
    appearance: {role: nurse, clothing: light blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: icu, from: "07:00", to: "15:00", activity: ICU charge nurse, near: bed}
  - name: Dr. Robert Hale
    appearance: {role: doctor, clothing: white coat, accessories: [glasses, stethoscope]}
    itinerary:
      - {region: staff_lounge, from: "10:50", to: "11:30", activity: coffee break, near: armchair}
      - {region: doctors_offices, from: "11:35", to: "13:00", activity: paperwork, near: desk}
rationale: >-
  The complete schedule puts Elena Novak in the ICU for the 10:00-12:00 medication
  reconciliation, and the ICU entry confirms it. Sam Cole (same coat and glasses, no tablet) is on
  the Patient Ward round at that time, a resolvable trap; Dr. Hale in a white coat with glasses is
  in the lounge where the robot starts.
