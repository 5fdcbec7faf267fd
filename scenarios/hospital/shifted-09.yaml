format: mllm-search.scenario/1
id: hospital-shifted-09
title: The case conference overruns and delays Dr. Dubois's ICU round
environment: hospital
schedule_type: shifted
start_time: "14:10"
time_limit_min: 45
robot_start: {region: patient_ward}
query: >-
  Find Dr. Chloe Dubois, a doctor in a white coat with glasses and a red scarf, and give her the
  blood gas results for ICU bed 2.
target:
  name: Dr. Chloe Dubois
  appearance: {role: doctor, clothing: white coat, accessories: [glasses, red scarf]}
  itinerary:
    - {region: doctors_offices, from: "13:00", to: "14:40", activity: case conference, near: chair}
    - {region: icu, from: "14:45", to: "16:00", activity: afternoon round, near: bed}
user_schedule:
  - "13:00-14:00 case conference in the Doctors' Offices"
  - "14:00-16:00 afternoon round in the ICU"
  - "16:00-17:00 teaching session in the Staff Lounge"
database:
  - "Doctors' Offices 13:55: the case conference is running over (complex case presented by Dr. Chloe Dubois); expected to end about 14:40."
  - "ICU charge nurse: the afternoon round starts when Dr. Dubois arrives; Dr. Paul Meyer is covering the ICU until then."
  - "Patient Ward: bed 2 is free from 15:00."
distractors:
  - name: Dr. Paul Meyer
    appearance: {role: doctor, clothing: white coat, accessories: [glasses]}
    itinerary:
      - {region: icu, from: "13:30", to: "15:00", activity: covering the ICU, near: monitor}
  - name: Dr. Raj Patel
    appearance: {role: doctor, clothing: white coat}
    itinerary:
      - {region: doctors_offices, from: "13:00", to: "14:40", activity: case conference, near: desk}
      - {region: patient_ward, from: "14:45", to: "16:00", activity: ward work, near: bed}
  - name: Nurse Clara Roth
    appearance: {role: nurse, clothing: light blue scrubs, accessories: [face mask, red scarf]}
    itinerary:
      - {region: icu, from: "07:00", to: "15:00", activity: ICU charge nurse, near: bed}
rationale: >-
  The schedule puts Dr. Dubois on her ICU round from 14:00, but the conference she is presenting
  at runs until about 14:40, so at 14:10 she is in the Doctors' Offices; at 14:40 she goes to the
  ICU, where the charge nurse's entry says the round will start. Dr. Meyer in the ICU is a
  look-alike with glasses but no red scarf.
