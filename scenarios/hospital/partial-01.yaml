format: mllm-search.scenario/1
id: hospital-partial-01
title: An ICU nurse at a practical session in the Recovery Ward during a schedule gap
environment: hospital
schedule_type: partial
start_time: "11:00"
time_limit_min: 45
robot_start: {region: main_lobby}
query: >-
  Find Nurse Yuki Tanaka, an ICU nurse in light blue scrubs with a face mask and a pen light,
  and give her the replacement ID card from security.
target:
  name: Nurse Yuki Tanaka
  appearance: {role: nurse, clothing: light blue scrubs, accessories: [face mask, pen light]}
  itinerary:
    - {region: icu, from: "07:00", to: "10:25", activity: morning shift at beds 1-3, near: bed}
    - {region: recovery_ward, from: "10:30", to: "11:45", activity: post-operative monitoring practical, near: curtain}
    - {region: staff_lounge, from: "11:50", to: "12:30", activity: lunch, near: table}
    - {region: icu, from: "12:35", to: "19:00", activity: afternoon shift, near: monitor}
user_schedule:
  - "07:00-10:30 morning shift in the ICU (beds 1-3)"
  - "12:00-12:30 lunch in the Staff Lounge"
  - "12:30-19:00 ICU"
database:
  - "Education: post-operative monitoring practical for ICU nurses 10:30-11:45, held in the Recovery Ward (attendees: Y. Tanaka, M. Osei; trainer Nurse Ali Rahimi)."
  - "ICU 10:30-12:30: Nurse Grace Lin covers beds 1-3."
  - "Security: replacement ID cards are collected at the Main Lobby reception."
  - "Staff Lounge: new sofa delivered on Tuesday."
distractors:
  - name: Nurse Mina Osei
    appearance: {role: nurse, clothing: light blue scrubs, accessories: [pen light]}
    itinerary:
      - {region: recovery_ward, from: "10:30", to: "11:45", activity: attending the practical, near: trolley}
  - name: Nurse Grace Lin
    appearance: {role: nurse, clothing: light blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: icu, from: "07:00", to: "15:00", activity: covering beds 1-3, near: bed}
  - name: Nurse Ali Rahimi
    appearance: {role: nurse, clothing: blue scrubs, accessories: [stethoscope]}
    itinerary:
      - {region: recovery_ward, from: "10:00", to: "14:00", activity: running the practical, near: curtain}
rationale: >-
  The schedule has a 1.5 h gap (10:30-12:00) that contains 11:00. The education entry lists
  Y. Tanaka at the 10:30-11:45 practical in the Recovery Ward, and her ICU beds are covered by
  Nurse Lin. Two look-alike nurses: Mina Osei (no mask) at the same practical and Grace Lin
  (no pen light) in the ICU.
