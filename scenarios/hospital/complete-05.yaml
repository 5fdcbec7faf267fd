format: mllm-search.scenario/1
id: hospital-complete-05
title: Discharge papers ready; telling the daughter visiting in the Recovery Ward
environment: hospital
schedule_type: complete
start_time: "15:30"
time_limit_min: 45
robot_start: {region: main_lobby}
query: >-
  Find the visitor Grace Okafor, a woman in a red coat with a black handbag, and tell her that
  her father's discharge papers are ready at the nurses' station.
target:
  name: Grace Okafor
  appearance: {role: visitor, clothing: red coat, accessories: [black handbag]}
  itinerary:
    - {region: doctors_offices, from: "14:30", to: "15:00", activity: meeting Dr. Lin about her father, near: chair}
    - {region: recovery_ward, from: "15:05", to: "16:30", activity: visiting her father in bay 3, near: curtain}
    - {region: main_lobby, from: "16:35", to: "17:00", activity: collecting the papers, near: reception desk}
user_schedule:
  - "14:30-15:00 meeting with Dr. Lin in the Doctors' Offices about her father's care"
  - "15:05-16:30 visiting her father Samuel Okafor in the Recovery Ward, bay 3"
  - "16:30-17:00 collect her father's discharge papers at the Main Lobby"
database:
  - "Visitor log 15:02: Grace Okafor signed in for the Recovery Ward (patient Samuel Okafor, bay 3)."
  - "Recovery Ward visiting hours 15:00-17:00; at most two visitors per bay."
  - "Visitor log 15:10: Mr. Paul Harris signed in for the Patient Ward (patient Edith Harris)."
  - "Parking garage level 2 closed for resurfacing."
distractors:
  - name: Ms. Tanya Brooks
    appearance: {role: visitor, clothing: red coat}
    itinerary:
      - {region: main_lobby, from: "15:00", to: "16:15", activity: waiting for a taxi, near: chair}
  - name: Mr. Paul Harris
    appearance: {role: visitor, clothing: brown jacket, accessories: [flowers]}
    itinerary:
      - {region: patient_ward, from: "15:12", to: "16:30", activity: visiting his mother, near: bed}
  - name: Nurse Ali Rahimi
    appearance: {role: nurse, clothing: blue scrubs, accessories: [stethoscope]}
    itinerary:
      - {region: recovery_ward, from: "14:00", to: "18:00", activity: recovery nurse, near: trolley}
rationale: >-
  The complete schedule has Grace Okafor visiting her father in the Recovery Ward from 15:05 to
  16:30, confirmed by the 15:02 visitor log. Tanya Brooks wears a red coat too but has no
  handbag and waits in the Main Lobby where the robot starts.
